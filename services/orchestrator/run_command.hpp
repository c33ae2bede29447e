#pragma once
// `landsim run` (docs/architecture.md "Commands"): a scenario, with its --set overrides, flown into a run folder —
// distributed over DDS by the runtime module (its options: DistributedOptions), or --in-process.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "distributed.hpp"

namespace landsim::orchestrator {

struct RunOptions {
  std::string scenario, out;
  std::vector<std::string> sets;  // key=value overrides
  bool force = false;
  bool in_process = false;
  bool ros2 = false, type_information = false;  // the DDS names and types of every participant of the run
  DistributedOptions distributed;               // its out set from `out` when the run starts
};
CLI::App* add_run_command(CLI::App& app, RunOptions& o);
// The process exit code: 0, 3 (a vehicle diverged), 4 (a distributed run failed); throws on bad input before
// anything starts.
int run(const RunOptions& o);

}  // namespace landsim::orchestrator
