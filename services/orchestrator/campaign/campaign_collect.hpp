#pragma once
// `landsim campaign --collect DIR` (docs/campaigns.md "Results"): every finished run's rows merged, in run order,
// into DIR/campaign.db (tables runs, summary, limits, campaign) and DIR/campaign.csv, DIR/summary.csv, then the HTML
// report (DIR/report.html, PNGs in DIR/report/). The same runs give the same bytes, whoever flew them and in
// which order (the local cores, a Slurm array, a campaign interrupted and started again).
#include <optional>
#include <string>
#include <vector>

namespace landsim::orchestrator {

// `only`: the runs expected (--only); all of the campaign's when none. Returns the exit code: 0, or 4 when runs
// are missing (the tables hold those there are).
int collect_campaign(const std::string& dir, const std::optional<std::vector<long>>& only = std::nullopt,
                     bool report = true);

}  // namespace landsim::orchestrator
