#pragma once
// A run folder (DESIGN "Runs"): manifest (scenario and aircraft copies, version, mode), one CSV per vehicle,
// summary.json, and the per-vehicle summary table printed at the end.
#include <string>
#include <vector>

#include "landsim/sim/runner.hpp"

namespace landsim::orchestrator {

// `lines`: what the mode adds ("domain 57", the services started and those started elsewhere).
void write_manifest(const std::string& dir, const sim::Scenario& s, const std::string& mode,
                    const std::vector<std::string>& lines = {});
void write_summary(const std::string& dir, const sim::Scenario& s, const sim::RunResult& r, double wall_seconds);
std::string summary_table(const sim::Scenario& s, const sim::RunResult& r);

}  // namespace landsim::orchestrator
