#include "campaign_collect.hpp"


#include <cstdio>
#include <filesystem>
#include <iostream>

#include "campaign_folder.hpp"
#include "campaign_run.hpp"
#include "campaign_summary.hpp"
#include "python_command.hpp"
#include "usage_error.hpp"
#include "landsim/sim/table.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;
namespace {

std::string cell_text(const sim::Cell& c, const char* format = "%.3g") {
  char buf[64];
  if (const auto* d = std::get_if<double>(&c)) return std::snprintf(buf, sizeof buf, format, *d), buf;
  if (const auto* i = std::get_if<long long>(&c)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&c)) return *s;
  return "-";
}

// The summary as an engineer reads it at the end of a campaign.
void print_summary(const sim::Table& summary) {
  std::printf("%-28s %-8s %5s %10s %10s %6s %10s %10s %10s %s\n", "variant", "criterion", "landed", "mean", "sigma",
              "beyond", "P", "P upper", "required", "meets");
  for (const auto& r : summary.rows)
    std::printf("%-28s %-8s %5s %10s %10s %6s %10s %10s %10s %s\n", cell_text(r[0]).c_str(), cell_text(r[1]).c_str(),
                (cell_text(r[4]) + "/" + cell_text(r[3])).c_str(), cell_text(r[5]).c_str(), cell_text(r[6]).c_str(),
                cell_text(r[9]).c_str(), cell_text(r[10], "%.2e").c_str(), cell_text(r[12], "%.2e").c_str(),
                cell_text(r[14], "%.0e").c_str(), r[15].index() == 0 ? "-" : cell_text(r[15]) == "1" ? "yes" : "no");
}

// Writes a file of the campaign folder through a partial one renamed over it: whole or as it was.
template <class Write>
void replace(const fs::path& file, Write write) {
  const std::string partial = file.string() + ".partial";
  fs::remove(partial);
  write(partial);
  fs::rename(partial, file);
}

// The report of the Python package (libs/python/landsim/campaign_report.py), on the tables just written.
int run_report(const std::string& dir) { return run_python({"-m", "landsim.campaign_report", dir}); }

}  // namespace

int collect_campaign(const std::string& dir, const std::optional<std::vector<long>>& only, bool report) {
  const CampaignSetup setup = read_campaign_setup(dir);
  if (setup.columns.columns.empty())  // a folder of a landsim before the schema: its next start writes it
    throw UsageError(dir + "/setup.db: no table 'columns' (a campaign started by an older landsim): start the campaign "
                     "again with the same command, which writes it and flies only the runs not done");
  std::vector<long> expected;
  if (only) expected = *only;
  else
    for (long i = 0; i < setup.runs; ++i) expected.push_back(i);
  sim::Table runs{"runs", {}, {}};
  long missing = 0;
  for (long i : expected) {
    const std::string rows = rows_file_of(dir, i);
    if (!fs::exists(rows)) {
      ++missing;
      continue;
    }
    for (auto& t : sim::read_sqlite(rows)) {
      if (runs.columns.empty()) runs.columns = t.columns;
      if (t.columns != runs.columns)
        throw std::runtime_error(rows + ": its columns are not those of the other runs (another campaign's run?)");
      for (auto& r : t.rows) runs.rows.push_back(std::move(r));
    }
  }
  if (runs.columns.empty()) {
    std::cerr << "landsim campaign: no run of " << dir << " is done yet\n";
    return 4;
  }
  const sim::Table summary = summary_table(runs, setup.limits, setup.variants);
  const fs::path d(dir);
  replace(d / "campaign.db", [&](const std::string& f) { sim::write_sqlite(f, {runs, summary, setup.limits, setup.campaign, setup.columns}); });
  replace(d / "campaign.csv", [&](const std::string& f) { sim::write_csv(f, runs); });
  replace(d / "summary.csv", [&](const std::string& f) { sim::write_csv(f, summary); });
  print_summary(summary);
  std::cout << "campaign " << dir << ": " << expected.size() - static_cast<std::size_t>(missing) << " of "
            << expected.size() << " runs, " << runs.rows.size() << " rows -> " << (d / "campaign.db").string() << ", "
            << (d / "campaign.csv").string();
  if (missing > 0) {
    std::cout << "\nlandsim campaign: " << missing << " runs are not done yet: start the campaign again to fly them\n";
    return 4;
  }
  if (report) {
    if (run_report(dir) != 0) {
      std::cerr << "\nlandsim campaign: the report (python3 -m landsim.campaign_report) failed; the tables are written\n";
      return 1;
    }
    std::cout << ", " << (d / "report.html").string();
  }
  std::cout << "\n";
  return 0;
}

}  // namespace landsim::orchestrator
