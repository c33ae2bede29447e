#include "campaign_command.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "campaign_collect.hpp"
#include "campaign_folder.hpp"
#include "campaign_pool.hpp"
#include "campaign_run.hpp"
#include "campaign_slurm.hpp"
#include "landsim/sim/campaign_file.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;
namespace {

struct Share {
  long task = 0, tasks = 1;
};

Share parse_share(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      const Share s{std::stol(text.substr(0, slash)), std::stol(text.substr(slash + 1))};
      if (s.tasks >= 1 && s.task >= 0 && s.task < s.tasks) return s;
    }
  } catch (const std::exception&) {
  }
  throw UsageError("--share " + text + ": expected T/K with 0 ≤ T < K (a Slurm array task T of K)");
}

std::vector<sim::Override> overrides(const std::vector<std::string>& sets) {
  std::vector<sim::Override> o;
  for (const auto& s : sets) o.push_back(sim::parse_override(s));
  return o;
}

}  // namespace

CLI::App* add_campaign_command(CLI::App& app, CampaignOptions& o) {
  auto* cmd = app.add_subcommand("campaign", "a Monte Carlo campaign of landings (docs/campaigns.md)");
  cmd->add_option("campaign", o.file, "campaign YAML (deploy/campaigns/)");
  cmd->add_option("--out", o.out, "campaign folder (default campaigns/<campaign name>)");
  cmd->add_option("--runs", o.runs, "number of runs (default: the file's)")->check(CLI::Range(1L, 10000000L));
  cmd->add_option("--parallel", o.parallel, "runs at a time (default: one per core)")->check(CLI::Range(1, 4096));
  cmd->add_option("--only", o.only, "fly only this run (0-based index) and collect it")->check(CLI::NonNegativeNumber);
  cmd->add_option("--share", o.share, "fly only the runs i with i % K == T, without collecting (a Slurm array task)");
  cmd->add_option("--set", o.sets, "key=value: an override of the base scenario (docs/scenario-file.md \"Overrides\")");
  cmd->add_option("--collect", o.collect, "merge the finished runs of this campaign folder into its tables and report");
  cmd->add_flag("--distributed", o.distributed, "fly each run over DDS (the services of `landsim run`)");
  cmd->add_flag("--quiet", o.quiet, "no progress");
  cmd->add_flag("--force", o.force, "into a folder that holds another campaign, removing its runs first");
  cmd->add_flag("--slurm", o.slurm, "submit the runs as a Slurm array and the collection as a job after it");
  cmd->add_option("--array-size", o.array_size, "Slurm array tasks (default: min(runs, 1000))")->check(CLI::Range(1, 100000));
  return cmd;
}

int campaign(const CampaignOptions& o) {
  if (!o.collect.empty()) {
    if (!o.file.empty()) throw UsageError("--collect DIR takes no campaign file: the folder knows its campaign");
    return collect_campaign(o.collect);
  }
  if (o.file.empty()) throw UsageError("give a campaign file (or --collect DIR)");
  if (o.only && !o.share.empty()) throw UsageError("give either --only or --share");
  if (o.slurm && (o.only || !o.share.empty())) throw UsageError("--slurm shares the runs out itself: no --only, --share");
  const sim::Campaign c = sim::load_campaign(o.file, overrides(o.sets), o.runs);  // all checked before any run
  if (o.only && *o.only >= c.runs)
    throw UsageError("--only " + std::to_string(*o.only) + ": the campaign has runs 0…" + std::to_string(c.runs - 1));
  const std::string out = o.out.empty() ? "campaigns/" + fs::path(o.file).stem().string() : o.out;
  if (o.slurm) check_slurm_folder(fs::absolute(out).lexically_normal().string());  // before anything is written
  prepare_campaign_folder(out, c, o.sets, o.force);
  if (o.slurm) {  // docs/campaigns.md "On Slurm": the runs and the collection are the jobs'
    SlurmCampaign job{fs::absolute(o.file).lexically_normal().string(), fs::absolute(out).lexically_normal().string(),
                      fs::read_symlink("/proc/self/exe").string(),
                      o.array_size > 0 ? o.array_size : static_cast<int>(std::min<long>(c.runs, 1000)), o.sets, {}};
    if (o.runs > 0) job.task_options = {"--runs", std::to_string(o.runs)};
    if (o.parallel > 0) job.task_options.insert(job.task_options.end(), {"--parallel", std::to_string(o.parallel)});
    if (o.distributed) job.task_options.push_back("--distributed");
    const SlurmSubmission s = submit_to_slurm(job);
    std::cout << "campaign " << o.file << " -> " << job.out_dir << ": submitted to Slurm, array job " << s.array_job
              << " (" << job.array_size << " tasks), collect job " << s.collect_job << " after it" << std::endl;
    return 0;
  }

  std::vector<long> runs;
  if (o.only) {
    runs.push_back(*o.only);
  } else {
    const Share share = o.share.empty() ? Share{} : parse_share(o.share);
    for (long i = share.task; i < c.runs; i += share.tasks) runs.push_back(i);
  }
  std::vector<long> missing;
  for (long i : runs)
    if (!fs::exists(rows_file_of(out, i))) missing.push_back(i);
  const int parallel = o.parallel > 0 ? o.parallel : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!o.quiet)
    std::cout << "campaign " << o.file << " -> " << out << ": " << missing.size() << " of " << runs.size()
              << " runs to fly (" << c.variants.size() << " variants each), " << std::min<std::size_t>(parallel, missing.size())
              << " at a time" << (o.distributed ? ", over DDS" : ", in-process") << std::endl;
  try {
    fly_runs(c, missing, out, parallel, o.distributed, o.quiet);
  } catch (const CampaignStopped& e) {
    std::cerr << "landsim campaign: " << e.what() << "\n";
    return 130;
  }
  if (!o.share.empty()) return 0;  // the collection is the dependent job's (or `--collect`)
  if (o.only) return collect_campaign(out, std::vector<long>{*o.only});
  return collect_campaign(out);
}

}  // namespace landsim::orchestrator
