// Issue 37: a shared world of many variants, distributed. More than ten vehicles stalled every distributed run (the
// keyed run-level topics took Fast DDS's default of 10 instances): at the end with 12 (vehicle_end), at step 0 with 64
// (event). Worlds beyond one batch (65 vehicles: a writer sends two a turn) give the in-process histories bit for bit;
// a world the profile cannot carry is refused before anything starts (docs/runtime.md "What a run can hold").
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "harness.hpp"

using namespace harness;

namespace {

// shared_world.yaml's four variants copied to n vehicles, `seconds` long (tests/integration/many_vehicles.py).
std::string world_of(const std::string& dir, int n, double seconds) {
  const std::string file = dir + "/world_" + std::to_string(n) + ".yaml";
  std::string out;
  const int code = run({"/usr/bin/python3", std::string(LANDSIM_SOURCE_DIR) + "/tests/integration/many_vehicles.py",
                        LANDSIM_SOURCE_DIR, std::to_string(n), std::to_string(seconds), file},
                       &out, dir);
  if (code != 0) throw std::runtime_error("many_vehicles.py failed: " + out);
  return file;
}

// The world flown distributed and in process: every vehicle's history equal, every vehicle's end recorded.
void expect_every_history_as_in_process(int n, double seconds) {
  const std::string dir = temp_dir();
  const std::string file = world_of(dir, n, seconds);
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/distributed", "--quiet"}, &out, dir), 0) << out;
  EXPECT_EQ(out.find("XMLPARSER"), std::string::npos) << "the profile's check before the run left Fast DDS an error:\n" << out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &out, dir), 0) << out;
  const auto frames = static_cast<std::size_t>(seconds * 100);
  for (int v = 1; v <= n; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_GT(lines(dir + "/in-process" + name).size(), frames) << "vehicle " << v;
    EXPECT_TRUE(read_file(dir + "/distributed" + name) == read_file(dir + "/in-process" + name))
        << "vehicle " << v << " of " << n << ": the distributed and in-process histories differ";
  }
  EXPECT_EQ(lines(dir + "/distributed/vehicle_end.csv").size(), static_cast<std::size_t>(n) + 1) << "a header and a row a vehicle";
  const auto summary = read_json(dir + "/distributed/summary.json");
  ASSERT_EQ(summary["vehicles"].size(), static_cast<std::size_t>(n));
  for (const auto& v : summary["vehicles"]) EXPECT_EQ(v["end"], "end_time") << v.dump();
}

TEST(ManyVehicles, SixteenGiveEveryInProcessHistory) { expect_every_history_as_in_process(16, 4); }

TEST(ManyVehicles, SixtyFiveBeyondOneBatchGiveEveryInProcessHistory) { expect_every_history_as_in_process(65, 2); }

// A profile with Fast DDS's default of 10 instances on the run-level topics (the one that stalled): the run of 12
// vehicles is refused, exit 2, naming the file, line and limit, and nothing is started or written.
TEST(ManyVehicles, AWorldTheProfileCannotCarryIsRefusedBeforeAnyProcessStarts) {
  const std::string dir = temp_dir();
  const std::string file = world_of(dir, 12, 2);
  std::string xml = read_file(std::string(LANDSIM_SOURCE_DIR) + "/deploy/dds/landsim.xml");
  const std::string limits = "<max_instances>1025</max_instances>";
  for (auto at = xml.find(limits); at != std::string::npos; at = xml.find(limits)) xml.replace(at, limits.size(), "");
  const std::string profile = dir + "/ten_instances.xml";
  std::ofstream(profile) << xml;
  setenv("LANDSIM_DDS_PROFILE", profile.c_str(), 1);
  std::string out;
  const int code = run({bin("landsim"), "run", file, "--out", dir + "/run"}, &out, dir);
  unsetenv("LANDSIM_DDS_PROFILE");
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("the DDS profile cannot carry this run's 12 vehicles"), std::string::npos) << out;
  EXPECT_NE(out.find(profile + ":"), std::string::npos) << out;
  EXPECT_NE(out.find("data_writer profile 'config': max_instances 10 (Fast DDS's default), the run needs 13"),
            std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run")) << "a run folder was started";
  EXPECT_EQ(find_process({"landsim-", file}), -1) << "a service was started";
}

}  // namespace
