#pragma once
// Running `landsim` and its services as real processes from a test, and reading what they wrote.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "landsim/sim/topic_recording.hpp"

namespace harness {

inline std::string bin(const std::string& name) { return std::string(LANDSIM_BIN_DIR) + "/" + name; }
inline std::string scenario(const std::string& name) {
  return std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/" + name;
}
// CYCLONEDDS_URI for a Cyclone DDS program of tests/interop: loopback only, like every participant of a run.
inline std::string cyclone_uri() { return "file://" + std::string(LANDSIM_SOURCE_DIR) + "/deploy/dds/cyclone-loopback.xml"; }

// A fresh folder for this test.
inline std::string temp_dir(const std::string& tag = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("landsim-it-" + std::to_string(getpid()) + "-" + info->name() + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A run folder's JSON file (summary.json, manifest.json) parsed; null, and a test failure, if it is not JSON.
inline nlohmann::json read_json(const std::string& path) {
  try {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << path << ": " << e.what();
    return nullptr;
  }
}

// How many of a summary's vehicles landed on `what` ("deck", "runway") within the tolerances.
inline int landed_within_tolerances(const nlohmann::json& summary, const std::string& what) {
  int n = 0;
  for (const auto& v : summary["vehicles"]) n += v.value("landed_on", "") == what && v.value("within_tolerances", false);
  return n;
}

// A copy of deploy/scenarios/<name> in dir (its aircraft found from there), ended at `seconds` when given; its path,
// on every service's command line, tells this test's processes from those of runs in parallel.
inline std::string scenario_copy(const std::string& dir, const std::string& name, double seconds = 0) {
  std::string text = read_file(scenario(name));
  const std::string aircraft = "aircraft: " + std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft/";
  text.replace(text.find("aircraft: ../aircraft/"), 22, aircraft);
  if (seconds > 0)
    text = std::regex_replace(text, std::regex("\n  time: [0-9.]+ s"), "\n  time: " + std::to_string(seconds) + " s");
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A copy of a deploy/ scenario in dir with the aircraft path made absolute and `edits` (from, to) applied.
inline std::string edited_copy(const std::string& name, const std::string& dir, const std::string& as,
                               const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = read_file(scenario(name));
  text.replace(text.find("aircraft: ../aircraft/"), 22, "aircraft: " + std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft/");
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error(name + " has no '" + from + "'");
    text.replace(at, from.size(), to);
  }
  const std::string path = dir + "/" + as;
  std::ofstream(path) << text;
  return path;
}

inline std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// How often `what` occurs in `text`.
inline std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

inline std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

// A started process, the leader of a process group of its own (with the services it starts); its stdout+stderr go
// to a file. The group is killed when the Process goes, whatever the test's outcome: a test leaves nothing behind.
struct Process {
  pid_t pid = -1;
  pid_t group = -1;
  std::string output_file;
  int wait() {
    int status = 0;
    waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  // Waits at most `seconds`; returns the exit code, or −1 if still running.
  int wait_for(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return -1;
  }
  std::string output() const { return read_file(output_file); }
  ~Process() {
    if (group > 0) kill(-group, SIGKILL);
    if (pid > 0) waitpid(pid, nullptr, 0);
  }
  Process() = default;
  Process(Process&& o) noexcept : pid(o.pid), group(o.group), output_file(std::move(o.output_file)) {
    o.pid = o.group = -1;
  }
  Process& operator=(Process&&) = delete;
};

inline Process start(const std::vector<std::string>& argv, const std::string& output_file) {
  Process p;
  p.output_file = output_file;
  const pid_t test = getpid();
  p.pid = fork();
  if (p.pid == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // the test killed (a timeout): its processes go too
    if (getppid() != test) _exit(127);
    FILE* f = std::fopen(output_file.c_str(), "w");
    if (f) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  setpgid(p.pid, p.pid);  // as the child does: whichever runs first
  p.group = p.pid;
  return p;
}

// The first process whose command line contains all the needles and that `also` accepts (−1: none).
inline pid_t find_process(const std::vector<std::string>& needles, const std::function<bool(pid_t)>& also = {}) {
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = read_file(entry.path() / "cmdline");
    for (auto& c : cmd)
      if (c == '\0') c = ' ';
    bool all = true;
    for (const auto& n : needles) all = all && cmd.find(n) != std::string::npos;
    if (all && (!also || also(std::stoi(name)))) return std::stoi(name);
  }
  return -1;
}

// Every state a Cyclone consumer wrote to `received_csv` (vehicle, step, t, the 12 states) is the recorder's of the
// run in `run_dir`, field for field; returns how many it received.
inline std::size_t expect_received_as_recorded(const std::string& run_dir, const std::string& received_csv) {
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> recorded;
  for (const auto& l : lines(run_dir + "/vehicle_state.csv")) {
    auto f = fields(l);
    recorded[{f[0], f[1]}] = std::vector<std::string>(f.begin() + 2, f.begin() + 15);  // t and the 12 states
  }
  const auto received = lines(received_csv);
  for (std::size_t i = 1; i < received.size(); ++i) {
    const auto f = fields(received[i]);
    const auto it = recorded.find({f[0], f[1]});
    EXPECT_NE(it, recorded.end()) << received[i];
    if (it != recorded.end()) {
      // The same doubles: the recorder writes the fewest digits that read back to each, the consumer %.17g.
      const auto values = [](auto first, auto last) {
        std::vector<double> out;
        for (; first != last; ++first) out.push_back(std::strtod(first->c_str(), nullptr));
        return out;
      };
      EXPECT_EQ(values(f.begin() + 2, f.end()), values(it->second.begin(), it->second.end()))
          << "vehicle " << f[0] << " step " << f[1];
    }
  }
  return received.empty() ? 0 : received.size() - 1;
}

// The payloads recording.db holds for `topic` ("landsim/vehicle_state"), sorted (arrival orders differ between runs).
inline std::vector<std::vector<std::uint8_t>> recorded_payloads(const std::string& run_dir, const std::string& topic) {
  const std::string file = run_dir + "/recording.db";
  std::vector<std::vector<std::uint8_t>> out;
  for (const auto& t : landsim::sim::recorded_topics(file))
    if (t.name == topic) landsim::sim::for_each_message(file, [&](const landsim::sim::RecordedMessage& m) { out.push_back(m.data); }, t.id);
  std::sort(out.begin(), out.end());
  return out;
}

// Runs to completion; returns the exit code and fills output.
inline int run(const std::vector<std::string>& argv, std::string* output, const std::string& dir) {
  Process p = start(argv, dir + "/command-output.txt");
  const int code = p.wait();
  if (output) *output = p.output();
  return code;
}

}  // namespace harness
