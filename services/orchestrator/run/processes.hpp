#pragma once
// The run's child processes: spawned with their command lines, watched, stopped (docs/architecture.md "Behaviour under
// trouble": a service that dies is named, within the time it takes to notice an exit). A child gets SIGTERM when
// the orchestrator ends, however it ends.
#include <sys/resource.h>
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace landsim::orchestrator {

struct Child {
  std::string name;
  pid_t pid = -1;
  bool running = true;
  int status = 0;
  struct rusage usage {};  // once it has ended: its CPU time and context switches (wait4)
};

class Processes {
 public:
  ~Processes();
  // Starts `program args…`; its stdout/stderr go to log_file.
  void spawn(const std::string& name, const std::string& program, const std::vector<std::string>& args,
             const std::string& log_file);
  // The first child found to have exited since the last call, if any (non-blocking).
  std::optional<Child> reap();
  // SIGKILL to the child `pid` (one that stopped answering: no grace can help it), if it is ours; waits for it.
  void kill_now(pid_t pid);
  // SIGTERM to every running child, then SIGKILL after grace; waits for all.
  void stop_all(double grace_seconds);
  const std::vector<Child>& children() const { return children_; }
  static std::string describe(const Child& c);  // "exited with status 3", "killed by signal 9"

 private:
  std::vector<Child> children_;
};

}  // namespace landsim::orchestrator
