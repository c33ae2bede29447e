#pragma once
// `landsim design`: the autopilot loops of docs/specification.md §5, §6 designed for an aircraft at a trim, printed
// with the identified dynamics, every gain, and each closed loop's Hurwitz verdict, margins μk and step metrics;
// optionally the loops' step responses as CSV (for docs/tools/plot_autopilot_design.py).
#include <string>

namespace landsim::orchestrator {

int design_report(const std::string& aircraft_file, const std::string& config, double airspeed, double height,
                  const std::string& responses_csv);

}  // namespace landsim::orchestrator
