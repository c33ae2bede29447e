#pragma once
// `landsim takeover-study SCENARIO`: docs/specification.md §13's takeover study of the scenario's autoland variants
// (libs/sim/ takeover_study), printed as a table; optionally as CSV for docs/tools/plot_takeover.py.
#include <string>

namespace landsim::orchestrator {

int takeover_report(const std::string& scenario_file, const std::string& csv_file, double window);

}  // namespace landsim::orchestrator
