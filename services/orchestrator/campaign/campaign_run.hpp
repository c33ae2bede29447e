#pragma once
// One run of a campaign (docs/campaigns.md "Runs"): its dispersed values drawn, its concrete scenario saved as
// DIR/runs/<iiii>/scenario.yaml and flown from that text — in this process, or over DDS with --distributed — and
// its rows (one per variant) written to DIR/runs/<iiii>/rows.db when it is done; a refused scenario or a diverged
// vehicle is a row with its reason, not an error.
#include <string>

#include "landsim/sim/campaign_file.hpp"
#include "landsim/sim/table.hpp"

namespace landsim::orchestrator {

std::string run_folder_of(const std::string& dir, long run);  // DIR/runs/0017
std::string rows_file_of(const std::string& dir, long run);    // DIR/runs/0017/rows.db: present when the run is done

// A column of the `runs` table (docs/campaigns.md "Results"): its name, its role (key, dispersion, figure, criterion),
// the quantity it holds (what a reader finds it by, whatever it is called: "touchdown.sink_rate"), its unit ("1" for a
// count or a verdict, "" for a word, a dispersion's as its campaign file gives it) and a label for a plot's axis.
struct RunsColumn {
  std::string name, role, quantity, unit, label;
};
// The `runs` table's columns for this campaign, in order (docs/campaigns.md "Results"), and their names.
std::vector<RunsColumn> runs_schema(const sim::Campaign& c);
std::vector<std::string> runs_columns(const sim::Campaign& c);
// The schema as the `columns` table of setup.db and campaign.db: a row a column of `runs`, in its order.
sim::Table columns_table(const sim::Campaign& c);

// Flies run `run` and writes its rows (DIR/runs/<iiii>/rows.db, whole or not at all).
void fly_campaign_run(const sim::Campaign& c, long run, const std::string& dir, bool distributed);

// The rows of a run that ended without its own (its process killed by a signal): status "failed", `reason`.
void write_failed_run(const sim::Campaign& c, long run, const std::string& dir, const std::string& reason);

}  // namespace landsim::orchestrator
