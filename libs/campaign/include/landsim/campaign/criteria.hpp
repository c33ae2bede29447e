#pragma once
// The touchdown criteria of a campaign (docs/campaigns.md "Statistics after AC 120-28D"): each one's `runs` column,
// the side of its limit, and the probability of exceeding it that the AC requires (or ours where the AC gives none),
// with the source. The limits' values are the base scenario's
// tolerances (sim::TouchdownTolerances, docs/touchdown.md), in the column's unit.
#include <string>
#include <vector>

#include "landsim/campaign/exceedance.hpp"

namespace landsim::campaign {

struct Criterion {
  std::string name;             // short, long, lateral, sink, pitch, bank, heading
  std::string column;           // the `runs` column it judges (past_threshold_m, …)
  Side side;
  std::string unit;             // the column's unit
  double required_probability;  // of exceeding the limit, per landing
  std::string source;
};

// The seven, in the order of the `pass_*` columns.
const std::vector<Criterion>& touchdown_criteria();

}  // namespace landsim::campaign
