// Trustworthy runs (issue 12; docs/topic-contract.md "Ownership and liveness", docs/topic-contract.md "Ownership and liveness"): a service
// stopped is named within 2 s; the services leave when their orchestrator is gone, spawned or started by hand; a
// second atmosphere, ship or orchestrator on a running run's domain is refused and named, and the histories are the
// in-process runner's, bit for bit.
#include <gtest/gtest.h>

#include <iostream>
#include <regex>
#include <set>

#include "harness.hpp"
#include "landsim/dds/participant.hpp"

using namespace harness;

namespace {

// Waits until the run folder's vehicle_state.csv has `rows` lines (the run is surely in the middle).
void wait_rows(const std::string& run_dir, std::size_t rows, Process& landsim) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines(run_dir + "/vehicle_state.csv").size() < rows && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(lines(run_dir + "/vehicle_state.csv").size(), rows) << landsim.output();
}

// Whether no process of this test's scenario copy is left after `seconds`.
bool none_left(const std::string& file, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (find_process({"landsim-", "--scenario " + file}) == -1) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

class StopService : public ::testing::TestWithParam<std::string> {};

TEST_P(StopService, StopsTheRunWithinTwoSecondsNamingIt) {
  const std::string service = GetParam();
  const std::string dir = temp_dir("-" + service);
  const std::string file = scenario_copy(dir, "shared_world.yaml");
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--realtime", "5", "--quiet"},
                          dir + "/landsim.txt");
  wait_rows(dir + "/run", 400, landsim);
  const pid_t victim = find_process({"landsim-" + service, "--scenario " + file});
  ASSERT_GT(victim, 0) << "no process landsim-" << service;
  const auto stopped = std::chrono::steady_clock::now();
  kill(victim, SIGSTOP);  // hung: alive, its DDS threads as still as its loop
  double named = -1;  // when landsim's output names it
  while (named < 0 && std::chrono::steady_clock::now() - stopped < std::chrono::seconds(10)) {
    if (landsim.output().find("stopped answering") != std::string::npos)
      named = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const int code = landsim.wait_for(10.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
  kill(victim, SIGCONT);  // if it is still there
  ASSERT_NE(code, -1) << "landsim still running 10 s after " << service << " was stopped";
  EXPECT_EQ(code, 4);
  EXPECT_GE(named, 0.0) << "never named";
  EXPECT_LT(named, 2.0) << "named after " << named << " s";
  EXPECT_LT(seconds, 4.0) << "landsim left " << seconds << " s after the stop";
  std::cout << "  " << service << " stopped: named after " << named << " s, landsim exited " << code << " after "
            << seconds << " s\n";
  const std::string out = landsim.output();
  EXPECT_NE(out.find("service '" + service + "' (pid " + std::to_string(victim)), std::string::npos) << out;
  EXPECT_NE(out.find("stopped answering"), std::string::npos) << out;
  EXPECT_TRUE(none_left(file, 3.0)) << "a service of the run is left";
}

INSTANTIATE_TEST_SUITE_P(EachService, StopService,
                         ::testing::Values("atmosphere", "plant", "autopilot", "pilot", "recorder", "ship"),
                         [](const auto& param_info) { return param_info.param; });

TEST(Orchestrator, KilledLeavesNoServiceOfItsRunAfterThreeSeconds) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "shared_world.yaml");
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--realtime", "5", "--quiet"},
                          dir + "/landsim.txt");
  wait_rows(dir + "/run", 400, landsim);
  kill(landsim.pid, SIGKILL);
  landsim.wait();
  landsim.group = -1;  // what is left is what this test looks for
  const bool clean = none_left(file, 3.0);
  EXPECT_TRUE(clean) << "a service outlived its orchestrator by 3 s";
  if (!clean) kill(-landsim.pid, SIGKILL);
}

// Services started by hand (--attach) are nobody's children: they leave when the kernel says their orchestrator of
// this host has ended (libs/dds process_watch.hpp), within 2 s of its SIGKILL; elsewhere on its DDS lease. (A hung
// orchestrator — SIGSTOP — is not tested: docs/runtime.md "Behaviour under trouble" says why.)
TEST(Orchestrator, KilledInAttachModeServicesStartedByHandLeaveWithinTwoSeconds) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "default.yaml");
  const std::string domain = std::to_string(landsim::dds::reserve_domain());
  std::vector<Process> services;
  for (const std::string name : {"plant", "atmosphere", "autopilot", "recorder"}) {
    std::vector<std::string> argv{bin("landsim-" + name), "--domain", domain, "--scenario", file, "--name", name};
    if (name == "recorder") argv.insert(argv.end(), {"--out", dir + "/run"});
    services.push_back(start(argv, dir + "/" + name + ".log"));
  }
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--attach", "--domain", domain,
                           "--realtime", "2", "--quiet"},
                          dir + "/landsim.txt");
  wait_rows(dir + "/run", 300, landsim);
  const auto killed = std::chrono::steady_clock::now();
  const auto since_kill = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count(); };
  kill(landsim.pid, SIGKILL);
  landsim.wait();
  for (auto& s : services) {
    const int code = s.wait_for(std::max(2.0 - since_kill(), 0.0));
    std::cout << "  " << s.output_file << ": exit " << code << " after " << since_kill() << " s\n";
    if (code == -1) {  // late, or never: which, for the failure's message
      const int late = s.wait_for(8.0);
      std::cout << "  " << s.output_file << ": exit " << late << " after " << since_kill() << " s\n" << s.output();
    }
    EXPECT_EQ(code, 5) << s.output_file << ": still running 2 s after the orchestrator was killed, or exit " << code;
    if (code == 5) {
      EXPECT_NE(s.output().find("the run's orchestrator is gone"), std::string::npos) << s.output();
    }
  }
}

// Three intruders on a running run's domain, one after another: an atmosphere with another wind, a second ship and a
// second orchestrator. Each is refused and named, each one stands down, and the run's histories are the in-process
// runner's, bit for bit.
TEST(Intruders, ASecondAtmosphereShipOrOrchestratorIsRefusedAndChangesNothing) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "shared_world.yaml", 30);
  std::string windy = read_file(file);
  windy = std::regex_replace(windy, std::regex("speed: 10 kt"), "speed: 30 kt");
  const std::string other = dir + "/windy.yaml";
  std::ofstream(other) << windy;
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &out, dir), 0) << out;

  const std::string domain = std::to_string(landsim::dds::reserve_domain());
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", domain, "--realtime", "2",
                           "--quiet"},
                          dir + "/landsim.txt");
  wait_rows(dir + "/run", 300, landsim);
  const auto intrude = [&](const std::vector<std::string>& argv, const std::string& log) {
    Process p = start(argv, dir + "/" + log);
    const int code = p.wait_for(8.0);
    return std::pair{code, p.output()};
  };
  const auto [atmosphere, atmosphere_out] =
      intrude({bin("landsim-atmosphere"), "--domain", domain, "--scenario", other, "--name", "atmosphere"}, "atmosphere-2.log");
  EXPECT_EQ(atmosphere, 6) << atmosphere_out;
  EXPECT_NE(atmosphere_out.find("another process owns this role in the run: 'atmosphere'"), std::string::npos)
      << atmosphere_out;
  const auto [ship, ship_out] =
      intrude({bin("landsim-ship"), "--domain", domain, "--scenario", file, "--name", "ship"}, "ship-2.log");
  EXPECT_EQ(ship, 6) << ship_out;
  const auto [orchestrator, orchestrator_out] =
      intrude({bin("landsim"), "run", file, "--out", dir + "/second", "--attach", "--domain", domain,
               "--connect-timeout", "5", "--quiet"},
              "landsim-2.txt");
  EXPECT_EQ(orchestrator, 4) << orchestrator_out;
  EXPECT_NE(orchestrator_out.find("has a run already"), std::string::npos) << orchestrator_out;

  ASSERT_EQ(landsim.wait_for(60.0), 0) << landsim.output();
  const std::string said = landsim.output();
  EXPECT_NE(said.find("a second 'atmosphere'"), std::string::npos) << said;
  EXPECT_NE(said.find("a second 'ship'"), std::string::npos) << said;
  EXPECT_NE(said.find("a second 'orchestrator'"), std::string::npos) << said;
  for (int v = 1; v <= 4; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_TRUE(read_file(dir + "/run" + name) == read_file(dir + "/in-process" + name))
        << "vehicle " << v << ": the intruders changed the history";
  }
  // One ship state per step (a second ship once doubled them), and the air is the run's wind.
  std::set<std::string> steps;
  const auto ship_rows = lines(dir + "/run/ship_state.csv");
  for (std::size_t i = 1; i < ship_rows.size(); ++i)
    EXPECT_TRUE(steps.insert(fields(ship_rows[i]).at(0)).second) << "ship state of step " << fields(ship_rows[i]).at(0) << " twice";
  EXPECT_GT(steps.size(), 2900u);
}

}  // namespace
