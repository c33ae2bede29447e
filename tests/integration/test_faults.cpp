// A service killed mid-run stops the run within 2 s, naming the process, with a non-zero exit, and every
// recorded CSV readable up to its last complete line (docs/architecture.md "Behaviour under trouble").
#include <gtest/gtest.h>

#include <iostream>

#include "harness.hpp"

using namespace harness;

namespace {

// Every line of every CSV has the header's number of fields.
void expect_readable_csvs(const std::string& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".csv") continue;
    const auto ls = lines(entry.path());
    ASSERT_FALSE(ls.empty()) << entry.path();
    const auto n = fields(ls.front()).size();
    for (std::size_t i = 1; i < ls.size(); ++i) {
      if (ls[i].find('"') != std::string::npos) continue;  // quoted texts may hold commas
      ASSERT_EQ(fields(ls[i]).size(), n) << entry.path() << " line " << i + 1;
    }
  }
}

class KillService : public ::testing::TestWithParam<std::string> {};

TEST_P(KillService, StopsTheRunWithinTwoSecondsNamingIt) {
  const std::string service = GetParam();
  const std::string dir = temp_dir("-" + service);
  const std::string file = scenario_copy(dir, "shared_world.yaml");  // a copy of our own: its path tells our processes
  // Paced at 5x real time so that the run is surely in the middle when the service dies.
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--realtime", "5", "--quiet"},
                          dir + "/landsim.txt");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  while (lines(dir + "/run/vehicle_state.csv").size() < 400 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(lines(dir + "/run/vehicle_state.csv").size(), 400u) << landsim.output();
  const pid_t victim = find_process({"landsim-" + service, "--scenario " + file});
  ASSERT_GT(victim, 0) << "no process landsim-" << service;
  const auto killed = std::chrono::steady_clock::now();
  kill(victim, SIGKILL);
  const int code = landsim.wait_for(10.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  ASSERT_NE(code, -1) << "landsim still running 10 s after " << service << " was killed";
  EXPECT_NE(code, 0);
  EXPECT_LT(seconds, 2.0) << "noticed after " << seconds << " s";
  std::cout << "  " << service << " killed: landsim exited " << code << " after " << seconds << " s\n";
  const std::string out = landsim.output();
  EXPECT_NE(out.find("service '" + service + "'"), std::string::npos) << out;
  EXPECT_NE(out.find("killed by signal 9"), std::string::npos) << out;
  // No service is left behind, and what was recorded reads.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(find_process({"landsim-", "--scenario " + file}), -1);
  expect_readable_csvs(dir + "/run");
}

INSTANTIATE_TEST_SUITE_P(EachService, KillService,
                         ::testing::Values("atmosphere", "plant", "autopilot", "pilot", "recorder", "ship"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
