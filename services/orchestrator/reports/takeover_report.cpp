#include "takeover_report.hpp"

#include <cstdio>
#include <fstream>

#include "landsim/sim/table.hpp"
#include "landsim/sim/takeover_study.hpp"

namespace landsim::orchestrator {

int takeover_report(const std::string& scenario_file, const std::string& csv_file, double window) {
  const sim::Scenario s = sim::load_scenario(scenario_file);
  double pilot_flare = 0;
  for (const auto& v : s.vehicles)
    if (v.pilot) pilot_flare = v.pilot->flare_law.height;
  const auto outcomes = sim::takeover_study(s, sim::standard_takeover_points(pilot_flare), window);
  std::printf("takeover study (docs/specification.md §13), transients over %.0f s against each variant's automatic landing\n", window);
  std::printf("%-16s %-24s %8s %8s %10s %8s %10s %8s  %s\n", "variant", "takeover", "t, s", "h, m", "max ΔδB°",
              "max Δh m", "past thr m", "sink", "touchdown");
  std::ofstream csv;
  if (!csv_file.empty()) {
    csv.open(csv_file);
    csv << "variant,point,t,gear_height,max_elevator_difference_deg,max_height_difference_m,end,past_threshold_m,"
           "sink_mps,within\n";
  }
  for (const auto& o : outcomes) {
    const bool touched = o.end == sim::EndReason::kTouchdown;
    std::printf("%-16s %-24s %8.1f %8.1f %10.3f %8.2f %10.0f %8.2f  %s\n", o.variant.c_str(), o.point.c_str(), o.time,
                o.gear_height, o.max_elevator_difference / units::kDeg, o.max_height_difference,
                touched ? o.touchdown.past_threshold : 0.0, touched ? o.touchdown.sink_rate : 0.0,
                !o.took_over ? "no takeover" : !touched ? "no touchdown"
                : o.touchdown.within_tolerances() ? "within" : o.touchdown.violations.front().c_str());
    if (csv.is_open())
      csv << sim::csv_field(o.variant) << ',' << sim::csv_field(o.point) << ',' << o.time << ',' << o.gear_height << ','
          << o.max_elevator_difference / units::kDeg << ',' << o.max_height_difference << ','
          << sim::end_reason_name(o.end) << ',' << o.touchdown.past_threshold << ',' << o.touchdown.sink_rate << ','
          << (touched && o.touchdown.within_tolerances()) << '\n';
  }
  return 0;
}

}  // namespace landsim::orchestrator
