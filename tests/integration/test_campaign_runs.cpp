// `landsim campaign` (issue 13, docs/campaigns.md): the same table twice, run 17 alone bit for bit, a campaign
// killed half-way and started again, refused runs recorded, bad campaign files refused before any run, --set.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "harness.hpp"

namespace {

using namespace harness;
namespace fs = std::filesystem;

std::string four_variants() { return std::string(LANDSIM_SOURCE_DIR) + "/deploy/campaigns/four_variants.yaml"; }

int campaign(const std::vector<std::string>& args, std::string* output, const std::string& dir) {
  std::vector<std::string> argv{bin("landsim"), "campaign"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run(argv, output, dir);
}

// The rows of run `run` in a campaign.csv (its header first).
std::vector<std::string> rows_of(const std::string& csv, long run) {
  std::vector<std::string> out;
  const auto all = lines(csv);
  if (!all.empty()) out.push_back(all.front());
  for (std::size_t i = 1; i < all.size(); ++i)
    if (fields(all[i]).front() == std::to_string(run)) out.push_back(all[i]);
  return out;
}

std::size_t runs_done(const std::string& dir) {
  std::size_t n = 0;
  std::error_code e;
  for (const auto& r : fs::directory_iterator(dir + "/runs", e))
    n += fs::exists(r.path() / "rows.db");
  return n;
}

TEST(Campaign, SameTableTwiceAndRun17AloneBitForBit) {
  const std::string dir = temp_dir();
  std::string out;
  ASSERT_EQ(campaign({four_variants(), "--out", dir + "/a", "--parallel", "2"}, &out, dir), 0) << out;
  ASSERT_EQ(campaign({four_variants(), "--out", dir + "/b", "--parallel", "2", "--quiet"}, &out, dir), 0) << out;
  const std::string a = read_file(dir + "/a/campaign.csv");
  EXPECT_EQ(lines(dir + "/a/campaign.csv").size(), 1u + 40 * 4);
  EXPECT_EQ(a, read_file(dir + "/b/campaign.csv"));
  EXPECT_EQ(read_file(dir + "/a/summary.csv"), read_file(dir + "/b/summary.csv"));
  EXPECT_GT(count(a, ",landed,"), 100u);  // most land: the table is of touchdowns, not of refusals

  // Run 17 alone, in a folder of its own, gives its rows bit for bit.
  ASSERT_EQ(campaign({four_variants(), "--out", dir + "/c", "--only", "17", "--quiet"}, &out, dir), 0) << out;
  const auto alone = rows_of(dir + "/c/campaign.csv", 17);
  EXPECT_EQ(alone.size(), 5u);
  EXPECT_EQ(alone, rows_of(dir + "/a/campaign.csv", 17));

  // `landsim run` on the saved scenario flies the same landing: its last recorded frame is the row's touchdown.
  // (exit 3 when one of its vehicles diverged, as the campaign's row says: the pilot's flare may stall)
  const int code = run({bin("landsim"), "run", dir + "/a/runs/0017/scenario.yaml", "--in-process", "--out", dir + "/r17"},
                       &out, dir);
  const bool diverged = std::any_of(alone.begin() + 1, alone.end(),
                                    [](const std::string& r) { return r.find(",diverged,") != std::string::npos; });
  EXPECT_EQ(code, diverged ? 3 : 0)
      << out;
  const auto header = fields(lines(dir + "/a/campaign.csv").front());
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const auto row = fields(rows_of(dir + "/a/campaign.csv", 17)[1]);  // the first variant, vehicle 1
  ASSERT_EQ(row[column("status")], "landed");
  const auto frames = lines(dir + "/r17/vehicle_1.csv");
  const auto csv_header = fields(frames.front()), last = fields(frames.back());
  const auto csv_column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(csv_header.begin(), csv_header.end(), name) - csv_header.begin());
  };
  // The same double (each text reads back to its bits: %.17g in the table, the shortest such digits in the frames).
  EXPECT_EQ(std::stod(row[column("lateral_m")]), std::stod(last[csv_column("Zg")]));
  EXPECT_EQ(std::stod(row[column("sink_rate_mps")]), -std::stod(last[csv_column("climb_rate")]));

  // The report: the HTML names every variant, with its plots.
  const std::string html = read_file(dir + "/a/report.html");
  for (const char* variant : {"autoland R2", "autoland R1", "pilot", "takeover"}) EXPECT_NE(html.find(variant), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/a/campaign.db"));
  fs::remove_all(dir);
}

TEST(Campaign, KilledAfterHalfItsRunsAndStartedAgainGivesTheSameTable) {
  const std::string dir = temp_dir();
  std::string out;
  ASSERT_EQ(campaign({four_variants(), "--out", dir + "/whole", "--parallel", "2", "--quiet"}, &out, dir), 0) << out;
  {
    Process p = start({bin("landsim"), "campaign", four_variants(), "--out", dir + "/cut", "--parallel", "2"},
                      dir + "/cut.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
    while (runs_done(dir + "/cut") < 20 && std::chrono::steady_clock::now() < deadline && p.wait_for(0.05) == -1) {
    }
    ASSERT_GE(runs_done(dir + "/cut"), 20u) << p.output();
    ASSERT_LT(runs_done(dir + "/cut"), 40u) << "the campaign ended before it could be killed";
    kill(-p.group, SIGKILL);  // the campaign and its runs' processes, at once
    p.wait();
  }
  const std::size_t done = runs_done(dir + "/cut");
  ASSERT_EQ(campaign({four_variants(), "--out", dir + "/cut", "--parallel", "2"}, &out, dir), 0) << out;
  EXPECT_NE(out.find(std::to_string(40 - done) + " of 40 runs to fly"), std::string::npos) << out;
  EXPECT_EQ(read_file(dir + "/cut/campaign.csv"), read_file(dir + "/whole/campaign.csv"));
  fs::remove_all(dir);
}

// A run whose drawn values the scenario refuses is a row with the reason; the campaign goes on.
TEST(Campaign, RefusedRunsAreRecordedAndTheCampaignGoesOn) {
  const std::string dir = temp_dir();
  const std::string base = scenario_copy(dir, "pilot_landing.yaml");
  std::ofstream(dir + "/refusals.yaml") << "scenario: pilot_landing.yaml\nruns: 8\nseed: 3\n"
                                           "dispersions:\n  - key: initial.trim.airspeed\n"
                                           "    uniform: {low: 40 m/s, high: 80 m/s}\n";
  std::string out;
  ASSERT_EQ(campaign({dir + "/refusals.yaml", "--out", dir + "/c", "--quiet"}, &out, dir), 0) << out;
  const std::string csv = read_file(dir + "/c/campaign.csv");
  EXPECT_EQ(lines(dir + "/c/campaign.csv").size(), 9u);
  EXPECT_GT(count(csv, ",refused,"), 0u) << csv;
  EXPECT_NE(csv.find("outside the aircraft's envelope"), std::string::npos) << csv;
  EXPECT_GT(count(csv, ",landed,"), 0u) << csv;
  fs::remove_all(dir);
}

// --distributed: each run over DDS, the services of `landsim run`, gives the rows of the in-process runs bit for bit.
TEST(Campaign, DistributedRunsGiveTheRowsOfTheInProcessOnes) {
  const std::string dir = temp_dir();
  (void)scenario_copy(dir, "pilot_landing.yaml");
  std::ofstream(dir + "/wind.yaml") << "scenario: pilot_landing.yaml\nruns: 2\nseed: 5\n"
                                       "dispersions:\n  - key: initial.trim.x\n"
                                       "    normal: {mean: 0 m, sigma: 30 m}\n    offset: true\n";
  std::string out;
  ASSERT_EQ(campaign({dir + "/wind.yaml", "--out", dir + "/in-process", "--quiet"}, &out, dir), 0) << out;
  ASSERT_EQ(campaign({dir + "/wind.yaml", "--out", dir + "/dds", "--distributed", "--parallel", "1", "--quiet"}, &out, dir), 0)
      << out;
  EXPECT_EQ(count(read_file(dir + "/dds/campaign.csv"), ",landed,"), 2u);
  EXPECT_EQ(read_file(dir + "/dds/campaign.csv"), read_file(dir + "/in-process/campaign.csv"));
  EXPECT_TRUE(fs::exists(dir + "/dds/runs/0001/run/vehicle_state.csv"));  // the recorder's, of the DDS run
  fs::remove_all(dir);
}

// Bad campaign files: refused with file:line: field, before anything is created or flown.
TEST(Campaign, BadFilesAreRefusedNamingFileLineAndFieldBeforeAnyRun) {
  const std::string dir = temp_dir();
  (void)scenario_copy(dir, "campaign_base.yaml");
  struct Case {
    std::string dispersion, line_and_field, message;
  };
  const std::vector<Case> cases{
      {"  - key: atmosphere.wind.speed\n    gaussian: {mean: 5 m/s, sigma: 1 m/s}\n", ":6: field 'dispersions[0].gaussian'",
       "unknown distribution"},
      {"  - key: atmosphere.wind.speed\n    normal: {mean: 5 m/s, sigma: -1 m/s}\n", ":6: field 'dispersions[0].normal.sigma'",
       "must not be negative"},
      {"  - key: atmosphere.wind.speed\n    uniform: {low: 9 m/s, high: 3 m/s}\n", ":6: field 'dispersions[0].uniform.low'",
       "must be below high"},
      {"  - key: atmosphere.wind.speed\n    normal: {mean: 5 m/s, sigma: 1 m/s}\n    spread: 3\n",
       ":7: field 'dispersions[0].spread'", "unknown key"},
      {"  - key: atmosphere.wind.gustiness\n    normal: {mean: 5 m/s, sigma: 1 m/s}\n", ":5: field 'dispersions[0].key'",
       "does not exist in"},
      {"  - key: atmosphere.wind.direction\n    normal: {mean: 5 m/s, sigma: 1 m/s}\n", ":5: field 'dispersions[0].key'",
       "the scenario refuses atmosphere.wind.direction = 5 m/s"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string file = dir + "/bad" + std::to_string(i) + ".yaml";
    std::ofstream(file) << "scenario: campaign_base.yaml\nruns: 4\nseed: 1\ndispersions:\n" << cases[i].dispersion;
    std::string out;
    EXPECT_EQ(campaign({file, "--out", dir + "/out" + std::to_string(i)}, &out, dir), 2) << out;
    EXPECT_NE(out.find(file + cases[i].line_and_field), std::string::npos) << out;
    EXPECT_NE(out.find(cases[i].message), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(dir + "/out" + std::to_string(i))) << "nothing is created for a bad file";
  }
  fs::remove_all(dir);
}

// `landsim run --set`: the run flies the scenario with the value replaced, saved in its folder.
TEST(Campaign, SetOverridesAScenarioValueOfARun) {
  const std::string dir = temp_dir();
  const std::string base = scenario_copy(dir, "pilot_landing.yaml");
  std::string edited = read_file(base);
  edited.replace(edited.find("airspeed: 140 kt, height: 80 m"), 30, "airspeed: 72 m/s, height: 80 m");
  std::ofstream(dir + "/edited.yaml") << edited;
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", base, "--in-process", "--out", dir + "/set", "--set",
                 "initial.trim.airspeed=72 m/s"}, &out, dir), 0) << out;
  ASSERT_EQ(run({bin("landsim"), "run", dir + "/edited.yaml", "--in-process", "--out", dir + "/edited"}, &out, dir), 0) << out;
  EXPECT_EQ(read_file(dir + "/set/vehicle_1.csv"), read_file(dir + "/edited/vehicle_1.csv"));
  EXPECT_NE(read_file(dir + "/set/scenario.yaml").find("72 m/s"), std::string::npos);
  EXPECT_NE(read_file(dir + "/set/manifest.txt").find("set initial.trim.airspeed=72 m/s"), std::string::npos);

  EXPECT_EQ(run({bin("landsim"), "run", base, "--in-process", "--out", dir + "/bad", "--set", "initial.trim.speed=72 m/s"},
                &out, dir), 2);
  EXPECT_NE(out.find("field 'initial.trim.speed': unknown key"), std::string::npos) << out;
  EXPECT_EQ(run({bin("landsim"), "run", base, "--in-process", "--out", dir + "/bad", "--set", "vehicles[3].x=1"}, &out, dir), 2);
  EXPECT_NE(out.find("vehicles[3].x"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir + "/bad"));
  fs::remove_all(dir);
}

}  // namespace
