#pragma once
// The runs of a campaign on this machine's cores (docs/campaigns.md "One process per run"): each run in a child
// process of its own, `parallel` at a time — a run that crashes takes no other with it and is recorded as failed.
#include <stdexcept>
#include <string>
#include <vector>

#include "landsim/sim/campaign_file.hpp"

namespace landsim::orchestrator {

// A run stopped from outside: the campaign stops (exit 130), keeping what is done.
struct CampaignStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Flies `runs` (indices) into dir; returns when all are done. Throws CampaignStopped.
void fly_runs(const sim::Campaign& c, const std::vector<long>& runs, const std::string& dir, int parallel,
              bool distributed, bool quiet);

}  // namespace landsim::orchestrator
