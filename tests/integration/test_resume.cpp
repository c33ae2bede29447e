// Checkpoint and resume (issue 12, docs/runtime.md "Checkpoint and resume"): a run killed at about half its frames and
// resumed, or one whose service is killed and restarted, ends with the histories of an uninterrupted run.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "harness.hpp"

using namespace harness;

namespace {

// The shared world (four vehicles, the pilot, the ship, turbulence: every service but trajopt) for 20 s.
constexpr double kSeconds = 20;
constexpr std::size_t kStateLines = 4 * 2001 + 4 + 1;  // four vehicles' states, their trim points, the header

std::vector<std::string> sorted_lines(const std::string& path) {
  auto l = lines(path);
  std::sort(l.begin(), l.end());
  return l;
}

// summary.json but the wall time's and the processes' use of the machine.
nlohmann::json summary_figures(const std::string& dir) {
  nlohmann::json j = read_json(dir + "/summary.json");
  for (const char* key : {"wall_time_s", "real_time_factor", "processes"}) j.erase(key);
  return j;
}

// The events of the flight (mode changes, takeovers, divergences, gaps), in any order.
std::vector<std::string> flight_events(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& l : lines(dir + "/events.csv"))
    for (const char* kind : {",mode,", ",takeover,", ",diverged,", ",sequence_gap,"})
      if (l.find(kind) != std::string::npos) out.push_back(l);
  std::sort(out.begin(), out.end());
  return out;
}

// Every history of `run` equals the uninterrupted one's: the frame files byte for byte, each topic's file line for
// line (in arrival order: sorted), the summary's figures, the flight's events.
void expect_equal_histories(const std::string& whole, const std::string& run) {
  for (int v = 1; v <= 4; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_GT(lines(whole + name).size(), 2000u);
    EXPECT_TRUE(read_file(whole + name) == read_file(run + name)) << name << " differs";
  }
  for (const char* topic : {"vehicle_state", "air_data", "controls", "vehicle_end", "ship_state"}) {
    const std::string name = "/" + std::string(topic) + ".csv";
    EXPECT_TRUE(sorted_lines(whole + name) == sorted_lines(run + name)) << name << " differs";
  }
  // The recording of every topic (docs/recording.md): the same samples of the flight, byte for byte, each once —
  // the rows recorded after the checkpoint were taken out before the resumed recorder went on.
  for (const char* topic : {"vehicle_state", "air_data", "controls", "vehicle_end", "ship_state"}) {
    const auto recorded = recorded_payloads(whole, std::string("landsim/") + topic);
    EXPECT_EQ(recorded.size() + 1, lines(whole + "/" + topic + ".csv").size()) << topic;
    EXPECT_TRUE(recorded == recorded_payloads(run, std::string("landsim/") + topic)) << topic << " recorded differs";
  }
  EXPECT_EQ(summary_figures(whole), summary_figures(run));
  EXPECT_EQ(flight_events(whole), flight_events(run));
  EXPECT_EQ(read_file(run + "/events.csv").find("sequence_gap"), std::string::npos);
}

// Waits until the run in `out` has recorded about half its states and has a complete checkpoint.
void wait_for_half(const std::string& out, Process& landsim) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto checkpointed = [&] {
    if (!std::filesystem::is_directory(out + "/checkpoints")) return false;
    for (const auto& e : std::filesystem::directory_iterator(out + "/checkpoints"))
      if (std::filesystem::exists(e.path() / "complete")) return true;
    return false;
  };
  while (!(lines(out + "/vehicle_state.csv").size() >= kStateLines / 2 && checkpointed()) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(checkpointed()) << landsim.output();
  ASSERT_LT(lines(out + "/vehicle_state.csv").size(), kStateLines) << "the run ended before it was cut";
}

TEST(Resume, ARunKilledHalfwayAndResumedGivesTheUninterruptedHistories) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "shared_world.yaml", kSeconds);
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/whole", "--quiet"}, &out, dir), 0) << out;
  {
    Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/cut", "--checkpoint-every", "2", "--realtime", "4", "--quiet"},
                            dir + "/cut.txt");
    wait_for_half(dir + "/cut", landsim);
    std::cout << "  killed at " << lines(dir + "/cut/vehicle_state.csv").size() << " of " << kStateLines
              << " state lines\n";
    kill(-landsim.group, SIGKILL);  // landsim and every service it started
    landsim.wait();
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/cut/summary.json"));
  ASSERT_EQ(run({bin("landsim"), "resume", dir + "/cut", "--quiet"}, &out, dir), 0) << out;
  EXPECT_NE(out.find("from checkpoint "), std::string::npos) << out;
  expect_equal_histories(dir + "/whole", dir + "/cut");
  // A finished run is not resumed again.
  EXPECT_EQ(run({bin("landsim"), "resume", dir + "/cut"}, &out, dir), 2) << out;
}

class RestartFailed : public ::testing::TestWithParam<std::string> {};

TEST_P(RestartFailed, AKilledServiceIsRestartedFromTheLastCheckpointAndTheHistoriesAreEqual) {
  const std::string service = GetParam();
  const std::string dir = temp_dir("-" + service);
  const std::string file = scenario_copy(dir, "shared_world.yaml", kSeconds);
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/whole", "--quiet"}, &out, dir), 0) << out;
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--checkpoint-every", "2", "--realtime", "4",
                           "--restart-failed", "1", "--quiet"},
                          dir + "/landsim.txt");
  wait_for_half(dir + "/run", landsim);
  const pid_t victim = find_process({"landsim-" + service, "--scenario " + file});
  ASSERT_GT(victim, 0) << "no process landsim-" << service;
  kill(victim, SIGKILL);
  const int code = landsim.wait_for(120.0);
  const std::string output = landsim.output();
  ASSERT_EQ(code, 0) << output;
  EXPECT_NE(output.find("service '" + service + "'"), std::string::npos) << output;
  EXPECT_NE(output.find("restarting every service from checkpoint"), std::string::npos) << output;
  expect_equal_histories(dir + "/whole", dir + "/run");
}

INSTANTIATE_TEST_SUITE_P(EachService, RestartFailed, ::testing::Values("autopilot", "plant", "recorder"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
