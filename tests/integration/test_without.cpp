// `landsim run SCENARIO --without SERVICE[,SERVICE…]` (issue 11): the run waits for the services named to appear on
// its domain, started elsewhere; one that does not appear stops the run, named, with nothing left running; one
// started by hand from the printed command line takes the place of the one the run would have started.
#include <gtest/gtest.h>

#include <sstream>

#include "harness.hpp"
#include "landsim/dds/participant.hpp"

using namespace harness;

namespace {

// The words of the line after `marker` in the output of p (waits up to `seconds` for it).
std::vector<std::string> printed_command(const Process& p, const std::string& marker, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string out = p.output();
    const auto at = out.find(marker);
    const auto end = at == std::string::npos ? at : out.find('\n', at + marker.size());
    if (end != std::string::npos) {
      std::istringstream line(out.substr(at + marker.size(), end - at - marker.size()));
      std::vector<std::string> words;
      for (std::string w; line >> w;) words.push_back(w);
      return words;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return {};
}

TEST(Without, ServicesThatNeverAppearStopTheRunNamingThemWithNothingLeftRunning) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "default.yaml", 10);
  const auto started = std::chrono::steady_clock::now();
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--without", "autopilot,recorder",
                           "--connect-timeout", "3", "--quiet"},
                          dir + "/landsim.txt");
  const int code = landsim.wait_for(30.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::string out = landsim.output();
  ASSERT_NE(code, -1) << "landsim still running 30 s after its start: " << out;
  EXPECT_EQ(code, 4) << out;
  EXPECT_GE(seconds, 3.0);
  EXPECT_LT(seconds, 10.0) << out;
  EXPECT_NE(out.find("no 'autopilot' or 'recorder' appeared on domain "), std::string::npos) << out;
  EXPECT_NE(out.find("within 3 s (--without autopilot,recorder)"), std::string::npos) << out;
  EXPECT_NE(out.find("start the 'autopilot' with: " + bin("landsim-autopilot") + " --domain "), std::string::npos) << out;
  EXPECT_NE(out.find("start the 'recorder' with: " + bin("landsim-recorder") + " --domain "), std::string::npos) << out;
  const std::string manifest = read_file(dir + "/run/manifest.txt");
  EXPECT_NE(manifest.find("\ndomain "), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("started elsewhere autopilot recorder (--without autopilot,recorder)"), std::string::npos)
      << manifest;
  // The services it started (plant, atmosphere) are gone.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(find_process({"landsim-", "--scenario " + file}), -1);
}

TEST(Without, AnUnknownServiceOrOneTheRunDoesNotHaveIsRefusedBeforeAnythingStarts) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "default.yaml", 10);  // no ship, no pilot, no trajopt
  for (const auto& [without, message] : std::vector<std::pair<std::string, std::string>>{
           {"shipp", "--without shipp: no such service (the services: plant, atmosphere, ship, autopilot, pilot, "
                     "recorder, trajopt)"},
           {"orchestrator", "--without orchestrator: no such service"},
           {"atmosphere,ship", "--without ship: this scenario's run has no ship (its services: plant, atmosphere, "
                               "autopilot, recorder)"},
           {"trajopt", "--without trajopt: this scenario's run has no trajopt"}}) {
    std::string out;
    EXPECT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--without", without}, &out, dir), 2) << out;
    EXPECT_NE(out.find(message), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir + "/run")) << "a run folder was started";
    EXPECT_EQ(find_process({"landsim-", "--scenario " + file}), -1);
  }
}

TEST(Without, AnAtmosphereStartedByHandFromThePrintedLineGivesTheOrdinaryRun) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "default.yaml", 10);
  const int domain = landsim::dds::reserve_domain();  // ours while this test lives
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/without", "--without", "atmosphere",
                           "--domain", std::to_string(domain), "--quiet"},
                          dir + "/landsim.txt");
  const std::vector<std::string> command = printed_command(landsim, "start one with:\n  ", 20.0);
  ASSERT_FALSE(command.empty()) << landsim.output();
  // The run's id comes last (docs/topic-contract.md "Ownership and liveness"): the manifest's.
  const std::string manifest = read_file(dir + "/without/manifest.txt");
  const auto at = manifest.find("\nrun ");
  ASSERT_NE(at, std::string::npos) << manifest;
  const std::string run_id = manifest.substr(at + 5, manifest.find('\n', at + 1) - at - 5);
  const std::vector<std::string> expected{bin("landsim-atmosphere"), "--domain", std::to_string(domain), "--scenario",
                                          file, "--name", "atmosphere", "--run", run_id};
  ASSERT_EQ(command, expected) << landsim.output();
  Process atmosphere = start(command, dir + "/atmosphere.txt");
  ASSERT_EQ(landsim.wait_for(60.0), 0) << landsim.output() << atmosphere.output();
  EXPECT_EQ(atmosphere.wait_for(10.0), 0) << "the atmosphere started by hand did not stop with the run: "
                                          << atmosphere.output();
  EXPECT_NE(read_file(dir + "/without/manifest.txt").find("domain " + std::to_string(domain) + "\n"), std::string::npos);

  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/ordinary", "--quiet"}, &out, dir), 0) << out;
  const std::string a = read_file(dir + "/without/vehicle_1.csv"), b = read_file(dir + "/ordinary/vehicle_1.csv");
  EXPECT_GT(lines(dir + "/ordinary/vehicle_1.csv").size(), 1000u);
  EXPECT_TRUE(a == b) << "the run with an atmosphere started by hand differs from the ordinary run";
}

}  // namespace
