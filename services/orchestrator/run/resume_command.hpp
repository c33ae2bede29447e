#pragma once
// `landsim resume RUN_DIR` (docs/runtime.md "Checkpoint and resume"): a distributed run that was started with
// --checkpoint-every goes on from its last complete checkpoint — the same scenario file (unchanged since: it is
// compared with the run folder's copy), the same options — and ends with the histories of an uninterrupted run.
#include <CLI/CLI.hpp>

#include <string>

#include "distributed.hpp"

namespace landsim::orchestrator {

struct ResumeOptions {
  std::string run;  // the run folder
  bool quiet = false;
};

CLI::App* add_resume_command(CLI::App& app, ResumeOptions& o);
int resume(const ResumeOptions& o);  // the exit codes of `landsim run`; UsageError for a folder it cannot resume

// The options of a checkpointed run, kept in its folder (checkpoints/run.txt) for `landsim resume`.
void write_run_options(const sim::Scenario& s, const DistributedOptions& o);

}  // namespace landsim::orchestrator
