// Issue 12: each input problem is refused by `landsim run` before any process starts, naming file, line and
// field, with exit 2 and no run folder. The `landsim` under test is a copy beside stand-in services that only leave
// a mark when started, so "no process started" is seen, not inferred (a control run proves the marks appear).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "harness.hpp"

namespace {

namespace fs = std::filesystem;

const char* const kServices[] = {"atmosphere", "plant", "autopilot", "pilot", "recorder", "ship", "trajopt"};

// bin/landsim (a copy of the real one: it starts the services beside its own executable) and stand-ins that
// write dir/started-<name> and exit.
std::string landsim_with_stand_ins(const std::string& dir) {
  fs::create_directories(dir + "/bin");
  fs::copy_file(harness::bin("landsim"), dir + "/bin/landsim");
  fs::copy_file(harness::bin("landsim-runtime.so"), dir + "/bin/landsim-runtime.so");  // its distributed half
  for (const char* s : kServices) {
    const std::string path = dir + "/bin/landsim-" + s;
    std::ofstream(path) << "#!/bin/sh\ntouch '" << dir << "/started-" << s << "'\nexit 1\n";
    fs::permissions(path, fs::perms::owner_all);
  }
  return dir + "/bin/landsim";
}

int marks(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind("started-", 0) == 0;
  return n;
}

struct BadRun {
  const char* name;
  const char* from;  // in deploy/scenarios/shared_world.yaml
  const char* to;
  const char* field;
  const char* says;
};

class RefusedBeforeAnyProcess : public ::testing::TestWithParam<BadRun> {};

TEST_P(RefusedBeforeAnyProcess, ExitTwoNamingFileLineAndField) {
  const BadRun& c = GetParam();
  const std::string dir = harness::temp_dir();
  const std::string landsim = landsim_with_stand_ins(dir);
  const std::string good = harness::scenario_copy(dir, "shared_world.yaml", 5);
  std::string text = harness::read_file(good);
  const auto at = text.find(c.from);
  ASSERT_NE(at, std::string::npos) << c.from;
  text.replace(at, std::string(c.from).size(), c.to);
  const std::string bad = dir + "/bad.yaml";
  std::ofstream(bad) << text;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));

  std::string out;
  EXPECT_EQ(harness::run({landsim, "run", bad, "--out", dir + "/run", "--quiet"}, &out, dir), 2) << out;
  EXPECT_NE(out.find(bad + ":" + std::to_string(line) + ": field '" + c.field + "': "), std::string::npos) << out;
  EXPECT_NE(out.find(c.says), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir + "/run")) << "a run folder was made";
  EXPECT_EQ(marks(dir), 0) << "a service was started";
  EXPECT_EQ(harness::find_process({bad}), -1) << "a process of the bad scenario is running";
}

INSTANTIATE_TEST_SUITE_P(
    Issue12, RefusedBeforeAnyProcess,
    ::testing::Values(
        BadRun{"trim_below_ground", "height: 300 m, x: -5724.3 m", "height: -300 m, x: -5724.3 m",
               "vehicles[0].initial.trim.height", "must be positive"},
        BadRun{"pilot_airspeed", "pilot: {airspeed: 72 m/s}", "pilot: {airspeed: 1e300 m/s}",
               "vehicles[0].pilot.airspeed", "outside the aircraft's envelope"},
        BadRun{"duplicate_key", "pilot: {airspeed: 72 m/s}", "pilot: {airspeed: 72 m/s, airspeed: 80 m/s}",
               "vehicles[0].pilot.airspeed", "given twice"},
        BadRun{"end_beyond_a_day", "time: 5.000000 s", "time: 1e300 s", "end.time", "at most one day"},
        BadRun{"frame_too_short", "frame: 0.01 s", "frame: 1e-9 s", "frame", "at least 1 µs"},
        BadRun{"name_not_utf8", "name: pilot", "name: \xff\xfepilot", "vehicles[0].name", "not UTF-8"},
        BadRun{"aircraft_folder", "b747-100.yaml", "", "aircraft", "is a folder"}),
    [](const auto& info) { return std::string(info.param.name); });

// The control: the same copy on the good scenario starts the stand-ins (which exit at once, so the run fails).
TEST(RefusedBeforeAnyProcessControl, AGoodScenarioStartsTheStandIns) {
  const std::string dir = harness::temp_dir();
  const std::string landsim = landsim_with_stand_ins(dir);
  const std::string good = harness::scenario_copy(dir, "shared_world.yaml", 5);
  harness::Process p = harness::start({landsim, "run", good, "--out", dir + "/run", "--quiet"}, dir + "/output.txt");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (marks(dir) == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_GT(marks(dir), 0) << p.output();
}  // the Process kills the run's group

// trajopt's parameters: a name given twice was last-wins in `landsim optimize`; refused (exit 2) before any DDS.
TEST(OptimizeRefusesRepeatedParameters, OnTheCommandLineAndInTheFile) {
  const std::string dir = harness::temp_dir();
  std::string out;
  EXPECT_EQ(harness::run({harness::bin("landsim"), "optimize", "ship_guidance", "--param", "z0=1,psi0=0",
                          "--param", "z0=2"}, &out, dir), 2) << out;
  EXPECT_NE(out.find("--param: 'z0' given twice"), std::string::npos) << out;
  const std::string file = dir + "/params.yaml";
  std::ofstream(file) << "z0: 1500\npsi0: 0.5\nz0: -1500\n";
  EXPECT_EQ(harness::run({harness::bin("landsim"), "optimize", "ship_guidance", "--params-file", file}, &out, dir), 2)
      << out;
  EXPECT_NE(out.find(file + ":3: 'z0' given twice"), std::string::npos) << out;
}

// Issue 16's CLI hygiene: options that make no sense together are refused (exit 2, before anything starts) instead
// of being ignored; --version; results on stdout and logs on stderr, their level from --log-level.
TEST(CommandLine, OptionsOfADistributedRunAreRefusedInProcessAndVersionAndLogLevelWork) {
  const std::string dir = harness::temp_dir();
  const std::string file = harness::scenario_copy(dir, "elevator_step.yaml", 3);
  std::string out;
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--realtime", "2"}, {"--window", "5"},
                                                {"--attach", "--domain", "12"}, {"--domain", "12"},
                                                {"--checkpoint-every", "1"}, {"--without", "ship"}}) {
    std::vector<std::string> argv{harness::bin("landsim"), "run", file, "--in-process", "--out", dir + "/run"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    EXPECT_EQ(harness::run(argv, &out, dir), 2) << extra.front() << ": " << out;
    EXPECT_NE(out.find("--in-process excludes " + extra.front()), std::string::npos) << out;
  }
  EXPECT_FALSE(fs::exists(dir + "/run"));
  EXPECT_EQ(harness::run({harness::bin("landsim"), "run", file, "--attach"}, &out, dir), 2) << out;
  EXPECT_NE(out.find("--attach requires --domain"), std::string::npos) << out;
  EXPECT_EQ(harness::run({harness::bin("landsim"), "--version"}, &out, dir), 0) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("^landsim [0-9]+\\.[0-9]+\\.[0-9]+ \\([0-9a-f]{12}(-dirty)?\\)"))) << out;
  // The summary table on stdout, the progress lines on stderr; none of them at --log-level warn.
  const std::string run = harness::bin("landsim") + " run " + file + " --in-process --out " + dir + "/r";
  EXPECT_EQ(harness::run({"/bin/sh", "-c", run + "1 2> /dev/null"}, &out, dir), 0) << out;
  EXPECT_NE(out.find("vehicle"), std::string::npos) << out;
  EXPECT_EQ(out.find("t = "), std::string::npos) << out;
  EXPECT_EQ(harness::run({"/bin/sh", "-c", run + "2 > /dev/null"}, &out, dir), 0) << out;
  EXPECT_NE(out.find("t = "), std::string::npos) << out;
  EXPECT_EQ(harness::run({"/bin/sh", "-c", run + "3 --log-level warn > /dev/null"}, &out, dir), 0) << out;
  EXPECT_EQ(out.find("t = "), std::string::npos) << out;
}

}  // namespace
