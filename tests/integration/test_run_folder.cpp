// Nothing lost in the run folder (issue 12; docs/runtime.md "The run folder"): a write that fails stops the run
// naming the file, summary.json is the last file and atomic (a summary present means the run finished) and always
// valid JSON, and a folder that holds another run is refused unless --force.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "harness.hpp"

using namespace harness;

namespace {

// A tmpfs of `size` mounted on a folder of the test, unmounted when the test ends, however it ends.
struct SmallDisk {
  std::string path;
  bool mounted = false;
  SmallDisk(const std::string& at, const char* size) : path(at) {
    std::filesystem::create_directories(path);
    mounted = mount("tmpfs", path.c_str(), "tmpfs", 0, (std::string("size=") + size).c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted) umount2(path.c_str(), MNT_DETACH);
  }
};

// Python's strict JSON reader (no NaN, no raw control characters, UTF-8 only) reads the file.
bool strict_json(const std::string& path) {
  const std::string check = "/usr/bin/python3 -c \"import json,sys; json.load(open(sys.argv[1], encoding='utf-8'), "
                            "parse_constant=lambda c: sys.exit('not JSON: ' + c))\" '" + path + "'";
  return std::system(check.c_str()) == 0;
}

// Waits up to `seconds` for no process of this test's scenario copy to be left; whether none is.
bool none_left(const std::string& scenario_file, double seconds = 5) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (find_process({"landsim", scenario_file}) > 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return find_process({"landsim", scenario_file}) < 0;
}

class FullDisk : public ::testing::TestWithParam<bool> {};  // in-process or distributed

TEST_P(FullDisk, StopsTheRunNamingTheFileWithNoSummary) {
  const bool in_process = GetParam();
  const std::string dir = temp_dir(in_process ? "-in-process" : "-distributed");
  const std::string file = scenario_copy(dir, "shared_world.yaml");
  SmallDisk disk(dir + "/disk", "200k");
  if (!disk.mounted)
    GTEST_SKIP() << "cannot mount a 200 KB tmpfs here (" << std::strerror(errno)
                 << "): the full-disk test needs CAP_SYS_ADMIN";
  const std::string out_dir = disk.path + "/run";
  std::vector<std::string> argv{bin("landsim"), "run", file, "--out", out_dir, "--quiet"};
  if (in_process) argv.push_back("--in-process");
  Process landsim = start(argv, dir + "/landsim.txt");
  const int code = landsim.wait_for(60.0);
  const std::string out = landsim.output();
  ASSERT_NE(code, -1) << "landsim still running 60 s after its start on a full disk: " << out;
  EXPECT_NE(code, 0) << out;
  EXPECT_NE(out.find("cannot write '" + out_dir + "/"), std::string::npos) << out;
  EXPECT_NE(out.find("No space left on device"), std::string::npos) << out;
  if (!in_process) {
    EXPECT_NE(out.find("service 'recorder'"), std::string::npos) << out;
  }
  EXPECT_FALSE(std::filesystem::exists(out_dir + "/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(out_dir + "/.summary.json.partial"));
  EXPECT_TRUE(none_left(file)) << "a process of the run is left";
}

INSTANTIATE_TEST_SUITE_P(RunModes, FullDisk, ::testing::Values(true, false),
                         [](const auto& mode) { return mode.param ? "InProcess" : "Distributed"; });

// The issue's case: a run killed mid-way into the folder of an earlier (finished) run kept that run's summary.
TEST(RunFolder, ARunKilledMidWayLeavesNoSummaryNotEvenAnEarlierRunsOne) {
  const std::string dir = temp_dir(), out_dir = dir + "/run";
  const std::string earlier = scenario_copy(temp_dir("-earlier"), "shared_world.yaml", 2);
  // 1200 s: the in-process run is surely mid-way when killed (the distributed one is paced).
  const std::string file = scenario_copy(dir, "shared_world.yaml", 1200);
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", earlier, "--out", out_dir}, &out, dir), 0) << out;
  ASSERT_TRUE(std::filesystem::exists(out_dir + "/summary.json"));
  ASSERT_LT(lines(out_dir + "/vehicle_1.csv").size(), 400u);  // the progress below is the new run's
  for (const bool in_process : {true, false}) {
    SCOPED_TRACE(in_process ? "in-process" : "distributed");
    std::vector<std::string> argv{bin("landsim"), "run", file, "--out", out_dir, "--force", "--quiet"};
    if (in_process) argv.push_back("--in-process");
    if (!in_process) argv.insert(argv.end(), {"--realtime", "5"});
    Process landsim = start(argv, dir + "/landsim.txt");
    // The new run's progress: vehicle_1.csv was the earlier run's short one, vehicle_state.csv is the recorder's only.
    const std::string progress = out_dir + (in_process ? "/vehicle_1.csv" : "/vehicle_state.csv");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(40);
    while (lines(progress).size() < 400 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_GE(lines(progress).size(), 400u) << landsim.output();
    kill(landsim.pid, SIGKILL);
    EXPECT_EQ(landsim.wait(), 128 + SIGKILL);
    EXPECT_TRUE(none_left(file)) << "a process of the run is left";
    EXPECT_FALSE(std::filesystem::exists(out_dir + "/summary.json")) << "a summary beside an unfinished run's CSVs";
    EXPECT_NE(read_file(out_dir + "/manifest.txt").find(in_process ? "mode in-process" : "mode distributed"),
              std::string::npos);
  }
}

// Issue 14: Fast DDS and OpenSSL are the distributed runtime's (build/bin/landsim-runtime.so, loaded by a distributed
// command); an in-process run maps neither. The dynamic loader says what it loads (LD_DEBUG=files, on stderr).
TEST(RunFolder, AnInProcessRunLoadsNoDdsAndADistributedOneLoadsTheRuntimeModule) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "elevator_step.yaml", 1);
  setenv("LD_DEBUG", "files", 1);
  std::string local, distributed;
  const int in_process = run({bin("landsim"), "run", file, "--in-process", "--out", dir + "/local"}, &local, dir);
  const int over_dds = run({bin("landsim"), "run", file, "--out", dir + "/dds", "--quiet"}, &distributed, dir);
  unsetenv("LD_DEBUG");
  ASSERT_EQ(in_process, 0) << local;
  ASSERT_EQ(over_dds, 0) << distributed;
  for (const char* library : {"libfastrtps", "libssl", "libcrypto", "landsim-runtime.so"})
    EXPECT_EQ(local.find(library), std::string::npos) << library << " loaded by the in-process run";
  for (const char* library : {"libfastrtps", "landsim-runtime.so"})
    EXPECT_NE(distributed.find(library), std::string::npos) << library << " not loaded by the distributed run";
  EXPECT_EQ(read_file(dir + "/local/vehicle_1.csv"), read_file(dir + "/dds/vehicle_1.csv"));
  std::filesystem::remove_all(dir);
}

TEST(RunFolder, AFolderHoldingAnotherRunIsRefusedBeforeAnythingStartsUnlessForced) {
  const std::string dir = temp_dir(), out_dir = dir + "/run";
  const std::string file = scenario_copy(dir, "shared_world.yaml", 2);
  std::string out;
  // A folder with files of its own but no run is no other run.
  std::filesystem::create_directories(out_dir);
  std::ofstream(out_dir + "/notes.txt") << "the user's\n";
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", out_dir}, &out, dir), 0) << out;
  std::ofstream(out_dir + "/vehicle_9.csv") << "step,t\n";  // a vehicle of some other run
  const std::string summary = read_file(out_dir + "/summary.json");
  for (const bool in_process : {true, false}) {
    std::vector<std::string> argv{bin("landsim"), "run", file, "--out", out_dir, "--quiet"};
    if (in_process) argv.push_back("--in-process");
    EXPECT_EQ(run(argv, &out, dir), 2) << out;
    EXPECT_NE(out.find("the run folder '" + out_dir + "' holds another run (aircraft.yaml, manifest.json, manifest.txt"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("--force"), std::string::npos) << out;
    EXPECT_EQ(read_file(out_dir + "/summary.json"), summary) << "the earlier run was changed";
    EXPECT_FALSE(std::filesystem::exists(out_dir + "/recorder.log")) << "a service was started";
  }
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", out_dir, "--force", "--quiet"}, &out, dir), 0) << out;
  EXPECT_FALSE(std::filesystem::exists(out_dir + "/vehicle_9.csv")) << "the other run's file stayed";
  EXPECT_EQ(read_file(out_dir + "/notes.txt"), "the user's\n");
  EXPECT_NE(read_file(out_dir + "/manifest.txt").find("mode distributed"), std::string::npos);
  EXPECT_TRUE(strict_json(out_dir + "/summary.json"));
}

// Names with quotes, backslashes and characters beyond ASCII give a valid summary.json; control characters and
// bytes that are no UTF-8 are either refused by the scenario's loader or still give a valid one.
TEST(RunFolder, SummaryJsonIsValidWhateverTheNames) {
  const std::string dir = temp_dir();
  const std::string original = read_file(scenario_copy(dir, "shared_world.yaml", 1));
  const auto renamed = [&](const std::string& tag, const std::string& first, const std::string& second) {
    std::string text = original;
    text.replace(text.find("name: pilot, glideslope"), 23, "name: " + first);
    text.replace(text.find("name: altitude + speed hold"), 27, "name: " + second);
    const std::string path = dir + "/" + tag + ".yaml";
    std::ofstream(path) << text;
    return path;
  };
  std::string out;
  const std::string odd = renamed("odd", R"("say \"hi\", back\\slash")", "Ä ϑ γ → landing, \"quoted\"");
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", odd, "--out", dir + "/odd"}, &out, dir), 0) << out;
  EXPECT_TRUE(strict_json(dir + "/odd/summary.json")) << read_file(dir + "/odd/summary.json");
  EXPECT_EQ(read_json(dir + "/odd/summary.json")["vehicles"][0]["name"], R"(say "hi", back\slash)") << "YAML's escapes";
  const std::string bytes = renamed("bytes", R"("tab\t bell\a")", "not UTF-8 \xFF\xC3 end");
  const int code = run({bin("landsim"), "run", "--in-process", bytes, "--out", dir + "/bytes"}, &out, dir);
  if (code == 2) {
    EXPECT_NE(out.find(bytes + ":"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir + "/bytes"));
  } else {
    ASSERT_EQ(code, 0) << out;
    EXPECT_TRUE(strict_json(dir + "/bytes/summary.json")) << read_file(dir + "/bytes/summary.json");
  }
}

TEST(RunFolder, ASummaryWithAQuotedNameAndADivergedVehicleIsJson) {
  // h1_seed_elevator.yaml's vehicle twice, the first named `a "quoted", name`: both leave the data (α past 15°)
  // after 16 s, and end diverged.
  const std::string dir = temp_dir();
  const std::string text = read_file(scenario_copy(dir, "h1_seed_elevator.yaml"));
  const std::size_t initial = text.find("initial:"), end = text.find("end:");
  std::string block;
  std::istringstream in(text.substr(initial, end - initial));
  for (std::string l; std::getline(in, l);) block += "    " + l + "\n";
  std::string two = text.substr(0, text.find("configuration:")) + "frame: 0.01 s\nvehicles:\n";
  for (const char* name : {R"('a "quoted", name')", "the seed's elevator"})
    two += std::string("  - name: ") + name + "\n    configuration: approach_flaps20\n" + block;
  two += text.substr(end);
  std::ofstream(dir + "/two.yaml") << two;
  std::string out;
  EXPECT_EQ(run({bin("landsim"), "run", "--in-process", dir + "/two.yaml", "--out", dir + "/run"}, &out, dir), 3) << out;
  EXPECT_TRUE(strict_json(dir + "/run/summary.json")) << read_file(dir + "/run/summary.json");
  const nlohmann::json summary = read_json(dir + "/run/summary.json");
  ASSERT_EQ(summary["vehicles"].size(), 2u) << two;
  EXPECT_EQ(summary["vehicles"][0]["name"], "a \"quoted\", name");
  for (const auto& v : summary["vehicles"]) {
    EXPECT_EQ(v["end"], "diverged");
    EXPECT_NE(v["message"].get<std::string>().find("angle of attack"), std::string::npos) << v.dump();
  }
  EXPECT_EQ(read_json(dir + "/run/manifest.json")["vehicles"][0]["name"], "a \"quoted\", name");
}

}  // namespace
