#pragma once
// `landsim flare-zone SCENARIO [--vehicle N]`: docs/specification.md §10's allowable flare-height zones for the pilot
// of the scenario's vehicle 1 as the scenario trims it, or of vehicle N (and of a vehicle 1 that lands on the deck) in
// the nominal air of its landing (sim::nominal_landing) — the directed search for the optimum over the thrust laws
// R1…R4 and K_y, printed as a table; optionally every zone on a K_y grid as CSV for the zone chart
// (docs/tools/plot_flare_zone.py, the seed's Fig. 5).
#include <optional>
#include <string>

namespace landsim::orchestrator {

int flare_zone_report(const std::string& scenario_file, const std::string& chart_csv, int chart_points,
                      std::optional<int> vehicle);

}  // namespace landsim::orchestrator
