#pragma once
// A run folder (docs/architecture.md "Runs"; docs/runtime.md "The run folder"): manifest (scenario and aircraft copies,
// version, mode), one CSV per vehicle, summary.json — written last and atomically, so a summary present means the run
// finished — and the per-vehicle summary table printed at the end. Every write is checked (sim::WriteError).
#include <sys/resource.h>

#include <string>
#include <vector>

#include "landsim/sim/runner.hpp"

namespace landsim::orchestrator {

// Now, UTC, ISO 8601 to the second ("2026-12-17T05:36:07Z").
std::string utc_now();

// Before anything starts: a folder that holds another run's files is refused (UsageError, exit 2) unless `force`,
// which removes them. With the recorder started elsewhere the CSV files are its, of this run, and stay.
void prepare_run_folder(const std::string& dir, bool force, bool recorder_elsewhere);

// `lines`: what the mode adds ("domain 57", the services started and those started elsewhere).
void write_manifest(const std::string& dir, const sim::Scenario& s, const std::string& mode,
                    const std::vector<std::string>& lines = {});
// What a process of the run used of the machine (issue 14: the breakdown per process of docs/runtime.md), from
// getrusage / wait4: user + system CPU, and its context switches — voluntary ones are its waits for data (wake-ups).
struct ProcessUsage {
  std::string name;
  double cpu_s = 0;
  long voluntary_switches = 0, involuntary_switches = 0;
};
ProcessUsage process_usage(const std::string& name, const struct rusage& u);
// `processes`: summary.json's line "processes" (the orchestrator's own and its children's, wall time aside the
// only figures that differ between two runs of one scenario).
void write_summary(const std::string& dir, const sim::Scenario& s, const sim::RunResult& r, double wall_seconds,
                   const std::vector<ProcessUsage>& processes = {});
std::string summary_table(const sim::Scenario& s, const sim::RunResult& r);

}  // namespace landsim::orchestrator
