#include "campaign_folder.hpp"

#include <unistd.h>

#include <filesystem>

#include "campaign_limits.hpp"
#include "campaign_run.hpp"
#include "landsim/sim/input_error.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;
namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "\n") + x;
  return s;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::size_t start = 0;
  while (start <= s.size() && !s.empty()) {
    const auto end = s.find('\n', start);
    v.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return v;
}

std::string value_of(const sim::Table& campaign, const std::string& key) {
  for (const auto& r : campaign.rows)
    if (std::get<std::string>(r[0]) == key) return std::get<std::string>(r[1]);
  return {};
}

sim::Table campaign_table(const sim::Campaign& c, const std::vector<std::string>& sets) {
  sim::Table t{"campaign", {"key", "value"}, {}};
  const auto add = [&](const char* k, const std::string& v) { t.rows.push_back({std::string(k), v}); };
  add("landsim", LANDSIM_VERSION);
  add("file", fs::absolute(c.file).lexically_normal().string());
  add("description", c.description);
  add("campaign_text", c.text);
  add("sets", joined(sets));
  add("scenario", fs::absolute(c.scenario_file).lexically_normal().string());
  add("seed", std::to_string(c.seed));
  add("runs", std::to_string(c.runs));
  add("variants", joined(c.variants));
  std::vector<std::string> keys;
  for (const auto& d : c.dispersions) keys.push_back(d.key);
  add("dispersions", joined(keys));
  return t;
}

}  // namespace

void prepare_campaign_folder(const std::string& dir, const sim::Campaign& c, const std::vector<std::string>& sets,
                             bool force) {
  const fs::path setup = fs::path(dir) / "setup.db";
  const sim::Table wanted = campaign_table(c, sets), limits = limits_table(c.base.tolerances), columns = columns_table(c);
  if (fs::exists(setup)) {
    const CampaignSetup held = read_campaign_setup(dir);
    const bool same = value_of(held.campaign, "campaign_text") == value_of(wanted, "campaign_text") &&
                      value_of(held.campaign, "sets") == value_of(wanted, "sets") &&
                      value_of(held.campaign, "file") == value_of(wanted, "file");
    if (!same && !force)
      throw UsageError("the folder '" + dir + "' holds another campaign (" + value_of(held.campaign, "file") +
                       (value_of(held.campaign, "sets").empty() ? "" : " with other --set") +
                       "); give another --out, or --force to remove its runs first");
    if (same && held.campaign.rows == wanted.rows && held.limits.rows == limits.rows && held.columns.rows == columns.rows) {  // already this campaign's, as it is: left alone (the tasks of a
      fs::create_directories(fs::path(dir) / "runs");  // Slurm array start at once: none rewrites it)
      return;
    }
    if (!same)
      for (const char* name : {"runs", "campaign.db", "campaign.csv", "summary.csv", "report", "report.html", "slurm"})
        fs::remove_all(fs::path(dir) / name);
  } else if (fs::exists(dir) && !fs::is_empty(dir) && !force) {
    throw UsageError("the folder '" + dir + "' is not empty and holds no campaign; give another --out");
  }
  fs::create_directories(fs::path(dir) / "runs");
  const std::string partial = setup.string() + "." + std::to_string(getpid()) + ".partial";  // one each: processes race
  fs::remove(partial);
  sim::write_sqlite(partial, {wanted, limits, columns});
  fs::rename(partial, setup);
}

CampaignSetup read_campaign_setup(const std::string& dir) {
  const fs::path setup = fs::path(dir) / "setup.db";
  if (!fs::exists(setup)) throw UsageError("'" + dir + "' holds no campaign (no setup.db)");
  CampaignSetup s;
  for (auto& t : sim::read_sqlite(setup.string())) {
    if (t.name == "campaign") s.campaign = std::move(t);
    if (t.name == "limits") s.limits = std::move(t);
    if (t.name == "columns") s.columns = std::move(t);
  }
  s.runs = std::stol(value_of(s.campaign, "runs"));
  s.variants = lines_of(value_of(s.campaign, "variants"));
  return s;
}

}  // namespace landsim::orchestrator
