#pragma once
// `landsim campaign` (docs/campaigns.md): a Monte Carlo campaign of landings on the local cores, over DDS per run
// (--distributed), or as a Slurm array (--slurm); `--collect DIR` merges what is done into the tables and the report.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace landsim::orchestrator {

struct CampaignOptions {
  std::string file, out, collect, share;
  long runs = 0;                // 0: the file's
  int parallel = 0;             // 0: one per core
  std::optional<long> only;
  std::vector<std::string> sets;
  bool distributed = false, quiet = false, force = false, slurm = false;
  int array_size = 0;           // Slurm array tasks (0: one per run up to 1000)
};

CLI::App* add_campaign_command(CLI::App& app, CampaignOptions& o);
int campaign(const CampaignOptions& o);

}  // namespace landsim::orchestrator
