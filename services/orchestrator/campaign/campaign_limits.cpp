#include "campaign_limits.hpp"

#include <map>

#include "landsim/campaign/criteria.hpp"
#include "landsim/core/units.hpp"

namespace landsim::orchestrator {

sim::Table limits_table(const sim::TouchdownTolerances& t) {
  const double deg = units::kDeg;
  // Each criterion's limits in its column's unit (the base scenario's tolerances, docs/specification.md §15).
  const std::map<std::string, std::pair<double, double>> bounds{
      {"short", {t.min_past_threshold, 0.0}},
      {"long", {0.0, t.max_past_threshold}},
      {"lateral", {-t.max_lateral, t.max_lateral}},
      {"sink", {0.0, t.max_sink}},
      {"pitch", {t.min_pitch / deg, t.max_pitch / deg}},
      {"bank", {-t.max_bank / deg, t.max_bank / deg}},
      {"heading", {-t.max_heading_error / deg, t.max_heading_error / deg}},
  };
  sim::Table limits{"limits",
                    {"criterion", "column", "side", "limit_low", "limit_high", "unit", "required_probability", "source"},
                    {}};
  for (const auto& c : campaign::touchdown_criteria()) {
    const auto [low, high] = bounds.at(c.name);
    const bool has_low = c.side != campaign::Side::kAbove, has_high = c.side != campaign::Side::kBelow;
    const char* side = c.side == campaign::Side::kAbove ? "above" : c.side == campaign::Side::kBelow ? "below" : "outside";
    limits.rows.push_back({c.name, c.column, std::string(side), has_low ? sim::Cell{low} : sim::Cell{},
                           has_high ? sim::Cell{high} : sim::Cell{}, c.unit, c.required_probability, c.source});
  }
  return limits;
}

}  // namespace landsim::orchestrator
