#pragma once
// The distributed runs alive on this host (`landsim runs`, issue 16; docs/topic-contract.md "Watching a run"): each
// orchestrator keeps a file /tmp/landsim-runs/<pid>.json — its domain, run id, scenario, run folder, and the
// simulated time reached, rewritten at most once a second — and removes it when it ends. An orchestrator killed by
// SIGKILL leaves its file behind: the listing skips a file whose process is gone.
#include <string>
#include <vector>

namespace landsim::orchestrator {

struct RunEntry {
  long pid = 0;
  int domain = -1;
  std::string run, scenario, out, started_utc;
  double t = 0, end_time = 0;  // s: reached, and the scenario's end
};

class RunRegistry {
 public:
  // The folder is LANDSIM_RUNS_DIR when set (tests), else /tmp/landsim-runs.
  explicit RunRegistry(RunEntry entry);
  ~RunRegistry();
  RunRegistry(const RunRegistry&) = delete;
  RunRegistry& operator=(const RunRegistry&) = delete;
  // The time reached; the file is rewritten when a second has passed since the last time.
  void reached(double t);

 private:
  void write() const;
  RunEntry entry_;
  std::string file_;
  double last_write_ = 0;  // steady-clock seconds
};

// The runs whose orchestrator is alive, by pid.
std::vector<RunEntry> live_runs();
// `landsim runs`: a table of live_runs() on stdout (a line saying there is none otherwise); 0.
int list_runs();

}  // namespace landsim::orchestrator
