#pragma once
// A campaign's folder (docs/campaigns.md "The campaign folder"): DIR/setup.db says which campaign it holds (the
// campaign file's text, the --set overrides, the runs, the variants, the limits), so that a campaign started again
// goes on where it was and a folder of another campaign is refused; DIR/runs/<iiii>/ holds each run.
#include <string>
#include <vector>

#include "landsim/sim/campaign_file.hpp"
#include "landsim/sim/table.hpp"

namespace landsim::orchestrator {

// Creates or checks DIR for the campaign: a folder holding another campaign (another file text or other --set) is
// refused (UsageError) unless `force`, which removes that campaign's files first.
void prepare_campaign_folder(const std::string& dir, const sim::Campaign& c, const std::vector<std::string>& sets,
                             bool force);

struct CampaignSetup {
  long runs = 0;
  std::vector<std::string> variants;
  sim::Table campaign, limits, columns;  // as stored (columns: the runs table's schema, campaign_run.hpp)
};
// DIR/setup.db; throws UsageError when DIR holds no campaign.
CampaignSetup read_campaign_setup(const std::string& dir);

}  // namespace landsim::orchestrator
