#pragma once
// One row of a campaign's `summary` table (docs/campaigns.md "Statistics after AC 120-28D"): a variant's samples of
// one criterion's column against its limit — the fit, the counted exceedances, the extrapolated probability and its interval, and
// whether the interval's upper bound meets the requirement. Plain values: the orchestrator makes the table.
#include <vector>

#include "landsim/campaign/exceedance.hpp"

namespace landsim::campaign {

struct CriterionSummary {
  NormalFit fit;                    // fit.n: the samples (the landed runs)
  long exceedances = 0;             // samples beyond the limit, counted
  Exceedance estimate;              // the fitted normal's probability beyond the limit, with its interval
  double required_probability = 0;
  bool meets = false;               // estimate.upper ≤ required_probability (no estimate: never)
};

CriterionSummary summarize(const std::vector<double>& samples, const Limit& limit, double required_probability,
                           double confidence = 0.95);

}  // namespace landsim::campaign
