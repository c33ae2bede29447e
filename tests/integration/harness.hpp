#pragma once
// Running `landsim` and its services as real processes from a test, and reading what they wrote.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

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

// A started process; its stdout+stderr go to a file.
struct Process {
  pid_t pid = -1;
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
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

inline Process start(const std::vector<std::string>& argv, const std::string& output_file) {
  Process p;
  p.output_file = output_file;
  p.pid = fork();
  if (p.pid == 0) {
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
  return p;
}

// Runs to completion; returns the exit code and fills output.
inline int run(const std::vector<std::string>& argv, std::string* output, const std::string& dir) {
  Process p = start(argv, dir + "/command-output.txt");
  const int code = p.wait();
  if (output) *output = p.output();
  return code;
}

}  // namespace harness
