#include "run_registry.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "run_folder.hpp"

namespace landsim::orchestrator {

namespace fs = std::filesystem;

namespace {

std::string folder() {
  const char* dir = std::getenv("LANDSIM_RUNS_DIR");
  return dir && *dir ? dir : "/tmp/landsim-runs";
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool alive(long pid) { return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

RunRegistry::RunRegistry(RunEntry entry) : entry_(std::move(entry)) {
  entry_.pid = getpid();
  entry_.started_utc = utc_now();
  entry_.scenario = fs::path(entry_.scenario).lexically_normal().string();
  file_ = folder() + "/" + std::to_string(entry_.pid) + ".json";
  try {
    if (fs::create_directories(folder()))  // for every user's runs, like /tmp
      fs::permissions(folder(), fs::perms::all | fs::perms::sticky_bit, fs::perm_options::add);
    write();
  } catch (const std::exception& e) {  // a listing is a convenience: the run goes on without it
    std::cerr << "landsim: the run is not listed by `landsim runs`: " << e.what() << "\n";
    file_.clear();
  }
  last_write_ = now();
}

RunRegistry::~RunRegistry() {
  if (!file_.empty()) std::remove(file_.c_str());
}

void RunRegistry::reached(double t) {
  entry_.t = t;
  if (file_.empty() || now() - last_write_ < 1.0) return;
  last_write_ = now();
  try {
    write();
  } catch (const std::exception&) {
  }
}

void RunRegistry::write() const {
  const nlohmann::ordered_json j{{"pid", entry_.pid},           {"domain", entry_.domain}, {"run", entry_.run},
                                 {"scenario", entry_.scenario}, {"out", entry_.out},       {"started_utc", entry_.started_utc},
                                 {"t", entry_.t},               {"end_time", entry_.end_time}};
  // Replaced whole (a reader never sees half a file), but not synced to the disk: this is called from the
  // orchestrator's lockstep loop, and a listing in /tmp need not outlive the machine.
  const std::string partial = file_ + ".partial";
  std::ofstream(partial) << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  fs::rename(partial, file_);
}

std::vector<RunEntry> live_runs() {
  std::vector<RunEntry> out;
  std::error_code error;
  for (const auto& f : fs::directory_iterator(folder(), error)) {
    if (f.path().extension() != ".json") continue;
    try {
      std::ifstream in(f.path());
      const nlohmann::json j = nlohmann::json::parse(in);
      RunEntry e{j.at("pid"), j.at("domain"), j.at("run"), j.at("scenario"), j.at("out"), j.at("started_utc"),
                 j.at("t"), j.at("end_time")};
      if (alive(e.pid)) out.push_back(e);
    } catch (const std::exception&) {  // a file being replaced, or not ours
    }
  }
  std::sort(out.begin(), out.end(), [](const RunEntry& a, const RunEntry& b) { return a.pid < b.pid; });
  return out;
}

int list_runs() {
  const std::vector<RunEntry> runs = live_runs();
  if (runs.empty()) {
    std::cout << "no landsim run alive on this host\n";
    return 0;
  }
  std::printf("%-8s %-6s %-16s %-28s %s\n", "pid", "domain", "progress", "run", "scenario -> run folder");
  for (const RunEntry& r : runs) {
    char progress[32];
    std::snprintf(progress, sizeof progress, "%.1f/%.0f s", r.t, r.end_time);
    std::printf("%-8ld %-6d %-16s %-28s %s -> %s\n", r.pid, r.domain, progress, r.run.c_str(), r.scenario.c_str(),
                r.out.c_str());
  }
  return 0;
}

}  // namespace landsim::orchestrator
