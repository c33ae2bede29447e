#pragma once
// `landsim campaign FILE --out DIR --slurm [--array-size K]` (issue 13; docs/campaigns.md "On Slurm"): an sbatch
// array whose task T runs the campaign's share T/K, and a job that collects once the array is over, whatever its
// tasks' outcome (afterany). Slurm is needed only here: sbatch is found on PATH, its configuration by SLURM_CONF.
#include <string>
#include <vector>

namespace landsim::orchestrator {

struct SlurmCampaign {
  std::string campaign_file;           // absolute
  std::string out_dir;                 // absolute: DIR
  std::string landsim;                 // the absolute path of the executable the jobs run
  int array_size = 1;                  // K: tasks 0 … K−1
  std::vector<std::string> overrides;  // "key=value", passed on to every task as --set key=value
  std::vector<std::string> task_options;  // further words of every task's command line (e.g. --runs 10, --distributed)
};

struct SlurmSubmission {
  std::string array_job, collect_job;  // Slurm's job ids
};

// Throws std::invalid_argument if an #SBATCH line cannot carry the folder (a blank, quote, backslash or '%' in it).
void check_slurm_folder(const std::string& out_dir);

// The scripts' text: DIR/slurm/array.sbatch and DIR/slurm/collect.sbatch. Throws std::invalid_argument for
// K < 1 or a folder that check_slurm_folder refuses.
std::string array_script(const SlurmCampaign& c);
std::string collect_script(const SlurmCampaign& c);

// Writes both scripts, submits the array with `sbatch --parsable`, then the collect job with
// --dependency=afterany:<array job>. A failed sbatch throws std::runtime_error with its stderr (and, if it is the
// collect job's, the array's job id).
SlurmSubmission submit_to_slurm(const SlurmCampaign& c);

}  // namespace landsim::orchestrator
