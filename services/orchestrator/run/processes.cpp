#include "processes.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace landsim::orchestrator {

Processes::~Processes() { stop_all(2.0); }

void Processes::spawn(const std::string& name, const std::string& program, const std::vector<std::string>& args,
                      const std::string& log_file) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    // A service never outlives the run: SIGTERM when the orchestrator ends, however it ends (even by SIGKILL).
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);
    const int fd = open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    execv(program.c_str(), argv.data());
    std::fprintf(stderr, "cannot start %s: %s\n", program.c_str(), std::strerror(errno));
    _exit(127);
  }
  children_.push_back({name, pid, true, 0});
}

std::optional<Child> Processes::reap() {
  for (auto& c : children_) {
    if (!c.running) continue;
    int status = 0;
    if (wait4(c.pid, &status, WNOHANG, &c.usage) == c.pid) {
      c.running = false;
      c.status = status;
      return c;
    }
  }
  return std::nullopt;
}

void Processes::kill_now(pid_t pid) {
  for (auto& c : children_)
    if (c.running && c.pid == pid) {
      kill(c.pid, SIGKILL);
      wait4(c.pid, &c.status, 0, &c.usage);
      c.running = false;
    }
}

void Processes::stop_all(double grace_seconds) {
  for (auto& c : children_)
    if (c.running) {
      kill(c.pid, SIGTERM);
      kill(c.pid, SIGCONT);  // a stopped one (the run's culprit, maybe) takes its SIGTERM too, and leaves cleanly
    }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_seconds);
  bool any = true;
  while (any && std::chrono::steady_clock::now() < deadline) {
    any = false;
    for (auto& c : children_) {
      if (!c.running) continue;
      if (wait4(c.pid, &c.status, WNOHANG, &c.usage) == c.pid) c.running = false;
      else any = true;
    }
    if (any) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& c : children_) {
    if (!c.running) continue;
    kill(c.pid, SIGKILL);
    wait4(c.pid, &c.status, 0, &c.usage);
    c.running = false;
  }
}

std::string Processes::describe(const Child& c) {
  if (WIFSIGNALED(c.status)) return "killed by signal " + std::to_string(WTERMSIG(c.status));
  if (WIFEXITED(c.status)) return "exited with status " + std::to_string(WEXITSTATUS(c.status));
  return "ended";
}

}  // namespace landsim::orchestrator
