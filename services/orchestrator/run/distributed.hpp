#pragma once
// `landsim run` over DDS (docs/architecture.md "Processes and data flow", "Time: lockstep"): spawns the services of the
// run's topology on its own domain — but those started elsewhere (--without, --attach), which it waits for — waits
// until each is ready, grants steps in a window, shows progress, stops the run when a service dies, collects the
// summaries and writes the run folder.
#include <string>
#include <vector>

#include "landsim/sim/runner.hpp"
#include "landsim/sim/scenario.hpp"

namespace landsim::orchestrator {

struct DistributedOptions {
  std::string out;          // run folder
  double realtime = 0;      // > 0: pace the grants at this multiple of real time
  long window = 20;         // lockstep window W (frames a vehicle may run ahead of the slowest)
  bool attach = false;      // spawn none: every service is started elsewhere on `domain`
  std::vector<std::string> without;  // the services started elsewhere (role names)
  double connect_timeout = 30;       // s: for a service started elsewhere to announce ready
  int domain = -1;          // −1: pick a free one
  bool quiet = false;       // no progress lines
  // Checkpoint and resume (docs/runtime.md): a checkpoint every this much simulated time (s, 0: none), the restarts
  // of every service from the last checkpoint when one dies, and the boundary to start from (0: step 0).
  double checkpoint_every = 0;
  int restart_failed = 0;
  long resume_from = 0;
  sim::RunResult* result = nullptr;  // the vehicles' results, when given (a campaign's run: campaign_run.cpp)
  std::string secure;       // DDS Security with the certificates of this folder (docs/security.md); empty: none
  // A run spread over hosts (docs/deployment.md): this is the file's orchestrator host, whose services and discovery
  // servers the orchestrator starts; the others' are started by `landsim host … --scenario` on theirs. Empty: one host.
  std::string deployment;
  // SERVICE=RUN_DIR: a recorded run's output of that service stands in for its model (docs/recording.md; the ship).
  std::vector<std::string> replay;
};

// Returns the process exit code: 0, 3 (a vehicle diverged), 4 (a service died or the run failed). Throws
// UsageError (usage_error.hpp) for a bad --without or a --secure folder without a file of the run's identities, before
// anything starts.
int run_distributed(const sim::Scenario& s, const DistributedOptions& o);
// One attempt of it, from o.resume_from (resume_command.cpp restarts it); service_died: it ended on a dead service.
int run_attempt(const sim::Scenario& s, const DistributedOptions& o, bool& service_died);

}  // namespace landsim::orchestrator
