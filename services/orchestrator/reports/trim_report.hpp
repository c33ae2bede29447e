#pragma once
// `landsim trim`: an aircraft trimmed at an airspeed, flight path and height (docs/specification.md §1), printed with
// its angle of attack, coefficients, controls and modes; optionally the eigenvalues as CSV.
#include <string>

namespace landsim::orchestrator {

int trim_report(const std::string& aircraft_file, const std::string& config, double airspeed, double path_deg,
                double height, const std::string& modes_csv);

}  // namespace landsim::orchestrator
