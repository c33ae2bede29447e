#include "campaign_pool.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "campaign_progress.hpp"
#include "campaign_run.hpp"
#include "landsim/sim/table.hpp"

namespace landsim::orchestrator {
namespace {

// The child: dies with the campaign (no orphan run goes on writing), writes its log into its run folder.
[[noreturn]] void fly_child(const sim::Campaign& c, long run, const std::string& dir, bool distributed) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  std::filesystem::create_directories(run_folder_of(dir, run));
  const int log = open((run_folder_of(dir, run) + "/log.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log >= 0) {
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
  }
  int code = 0;
  try {
    fly_campaign_run(c, run, dir, distributed);
  } catch (const std::exception& e) {
    std::cerr << "landsim campaign: run " << run << ": " << e.what() << "\n";
    try {
      write_failed_run(c, run, dir, e.what());
    } catch (const std::exception& e2) {
      std::cerr << "landsim campaign: run " << run << ": its rows cannot be written: " << e2.what() << "\n";
      code = 1;
    }
  }
  std::cout.flush();
  std::cerr.flush();
  _exit(code);
}

bool all_landed(const std::string& rows_file) {
  for (const auto& t : sim::read_sqlite(rows_file))
    for (const auto& r : t.rows)
      if (std::get<std::string>(r[3]) != "landed") return false;
  return true;
}

}  // namespace

void fly_runs(const sim::Campaign& c, const std::vector<long>& runs, const std::string& dir, int parallel,
              bool distributed, bool quiet) {
  CampaignProgress progress(static_cast<long>(runs.size()), quiet);
  std::map<pid_t, long> flying;
  std::size_t next = 0;
  while (next < runs.size() || !flying.empty()) {
    while (next < runs.size() && static_cast<int>(flying.size()) < parallel) {
      std::cout.flush();
      std::cerr.flush();
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("cannot start a run's process (fork failed)");
      if (pid == 0) fly_child(c, runs[next], dir, distributed);
      flying[pid] = runs[next++];
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error("lost the runs' processes (waitpid failed)");
    const auto it = flying.find(pid);
    if (it == flying.end()) continue;
    const long run = it->second;
    flying.erase(it);
    const std::string rows = rows_file_of(dir, run);
    if (!std::filesystem::exists(rows)) {
      // A run stopped from outside (Ctrl-C, a kill, the machine's OOM killer) is not a result: the campaign stops,
      // and started again flies that run anew. A crash of its own is recorded, and the campaign goes on.
      const bool stopped = WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM ||
                                                   WTERMSIG(status) == SIGHUP || WTERMSIG(status) == SIGKILL);
      if (stopped) {
        for (const auto& [other, r] : flying) kill(other, SIGTERM);
        for (std::size_t n = flying.size(); n > 0; --n) waitpid(-1, nullptr, 0);
        progress.finish();
        throw CampaignStopped("run " + std::to_string(run) + " was stopped by signal " +
                              std::to_string(WTERMSIG(status)) + ": the campaign stops (start it again to go on)");
      }
      const std::string why = WIFSIGNALED(status) ? "its process was killed by signal " + std::to_string(WTERMSIG(status))
                                                  : "its process exited with status " + std::to_string(WEXITSTATUS(status));
      write_failed_run(c, run, dir, why + " (" + run_folder_of(dir, run) + "/log.txt)");
    }
    progress.run_done(all_landed(rows));
  }
  progress.finish();
}

}  // namespace landsim::orchestrator
