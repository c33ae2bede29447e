#pragma once
// The limits a campaign's touchdowns are judged by (docs/campaigns.md "Statistics after AC 120-28D"): the base
// scenario's tolerances (docs/specification.md §15, sim::TouchdownTolerances) with the probability FAA AC 120-28D
// Appendix 3 requires of not exceeding each, as the `limits` table.
#include "landsim/sim/table.hpp"
#include "landsim/sim/touchdown_tolerances.hpp"

namespace landsim::orchestrator {

sim::Table limits_table(const sim::TouchdownTolerances& t);

}  // namespace landsim::orchestrator
