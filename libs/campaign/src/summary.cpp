// docs/campaigns.md "Statistics after AC 120-28D": one row of the summary table.
#include "landsim/campaign/summary.hpp"

#include <algorithm>

namespace landsim::campaign {

CriterionSummary summarize(const std::vector<double>& samples, const Limit& limit, double required_probability,
                           double confidence) {
  CriterionSummary s;
  s.fit = fit_normal(samples);
  s.exceedances = std::count_if(samples.begin(), samples.end(), [&](double x) { return beyond(x, limit); });
  s.estimate = exceedance(s.fit, limit, confidence);
  s.required_probability = required_probability;
  s.meets = s.fit.n >= 2 && s.estimate.upper <= required_probability;
  return s;
}

}  // namespace landsim::campaign
