#pragma once
// The `summary` table of a campaign (docs/campaigns.md "Statistics after AC 120-28D"): per variant and criterion,
// the landed runs' mean and σ, the counted exceedances and the probability of exceeding the limit from the fitted
// normal (libs/campaign), with its confidence interval, against the AC's required probability.
#include "landsim/sim/table.hpp"

namespace landsim::orchestrator {

// runs: the `runs` table; limits: the `limits` table; variants in their order.
sim::Table summary_table(const sim::Table& runs, const sim::Table& limits, const std::vector<std::string>& variants);

}  // namespace landsim::orchestrator
