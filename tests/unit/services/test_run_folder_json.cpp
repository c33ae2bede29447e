// summary.json and manifest.json are written by nlohmann-json (services/orchestrator/run/run_folder.hpp, issue 16):
// valid JSON whatever the names hold, a NaN or an infinity as null with the reason beside, and the provenance of
// the run in the manifest.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "landsim/sim/scenario.hpp"
#include "run_folder.hpp"

namespace {

using landsim::sim::RunResult;

nlohmann::json parsed(const std::string& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);  // throws on anything that is not JSON
}

// Python's json module, strict: no NaN, no raw control characters, UTF-8 only.
bool strict_json(const std::string& file) {
  const std::string check = "/usr/bin/python3 -c \"import json,sys; json.load(open(sys.argv[1], encoding='utf-8'), "
                            "parse_constant=lambda c: sys.exit('not JSON: ' + c))\" " + file;
  return std::system(check.c_str()) == 0;
}

struct RunFolderJson : testing::Test {
  // Each test its own folder: ctest runs them side by side.
  std::string dir = testing::TempDir() + "/landsim-run-folder-json-" +
                    testing::UnitTest::GetInstance()->current_test_info()->name() + "-" + std::to_string(getpid());
  landsim::sim::Scenario s = landsim::sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/shared_world.yaml");
  void SetUp() override {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
};

TEST_F(RunFolderJson, ADivergedStatesNaNIsNullWithItsReasonAndEveryNameIsValid) {
  s.vehicles[0].name = "a \"quoted\", name";
  s.vehicles[1].name = "tab\t, not UTF-8 \xFF\xC3 end";
  RunResult r;
  for (const auto& v : s.vehicles) {
    landsim::sim::VehicleResult vr;
    vr.vehicle = v.id;
    vr.last.t = 12.5;
    r.vehicles.push_back(vr);
  }
  r.vehicles[2].reason = landsim::sim::EndReason::kDiverged;
  r.vehicles[2].message = "vehicle 3: the state is not finite at t = 12.5 s";
  r.vehicles[2].last.x.setConstant(std::nan(""));
  r.vehicles[2].last.airspeed = INFINITY;
  landsim::orchestrator::write_summary(dir, s, r, 2.0, {{"plant \"1\"", 1.5, 10, 2}});
  const std::string file = dir + "/summary.json";
  EXPECT_TRUE(strict_json(file));
  const nlohmann::json j = parsed(file);
  EXPECT_EQ(j["vehicles"][0]["name"], "a \"quoted\", name");
  EXPECT_EQ(j["vehicles"][1]["name"], "tab\t, not UTF-8 \xEF\xBF\xBD\xEF\xBF\xBD end");  // U+FFFD for each bad byte
  const nlohmann::json& diverged = j["vehicles"][2];
  EXPECT_EQ(diverged["end"], "diverged");
  EXPECT_TRUE(diverged["x_m"].is_null());
  EXPECT_EQ(diverged["not_finite"]["x_m"], "NaN");
  EXPECT_EQ(diverged["not_finite"]["airspeed_mps"], "+infinity");
  EXPECT_EQ(diverged["t_s"], 12.5);
  EXPECT_FALSE(j["vehicles"][0].contains("not_finite"));
  EXPECT_EQ(j["processes"]["plant \"1\""]["voluntary_switches"], 10);
  EXPECT_EQ(j["real_time_factor"], 6.25);
}

TEST_F(RunFolderJson, TheManifestSaysWhatRanWhereFromWhichCommit) {
  landsim::orchestrator::write_manifest(dir, s, "distributed", {"domain 57", "run demo-1a2b", "started elsewhere none"});
  EXPECT_TRUE(strict_json(dir + "/manifest.json"));
  const nlohmann::json j = parsed(dir + "/manifest.json");
  EXPECT_EQ(j["mode"], "distributed");
  EXPECT_EQ(j["domain"], 57);
  EXPECT_EQ(j["run"], "demo-1a2b");
  EXPECT_EQ(j["started_elsewhere"], "none");
  EXPECT_EQ(j["seeds"]["turbulence"], 44);  // shared_world.yaml's
  EXPECT_EQ(j["vehicles"].size(), s.vehicles.size());
  EXPECT_FALSE(j["commit"].get<std::string>().empty());
  EXPECT_EQ(j["fast_dds"].get<std::string>().substr(0, 2), "2.");
  EXPECT_FALSE(j["command_line"].empty());  // this test's own
  EXPECT_FALSE(j["host"].get<std::string>().empty());
  EXPECT_TRUE(std::filesystem::exists(dir + "/manifest.txt"));  // for people, beside it
}

}  // namespace
