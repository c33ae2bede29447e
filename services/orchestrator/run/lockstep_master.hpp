#pragma once
// The lockstep master of a distributed run (docs/architecture.md "Time: lockstep"), executing a RunPlan on its
// domain: it starts the plan's services here (and waits for those started elsewhere), waits until every one is ready,
// grants steps in a window ahead of the slowest running vehicle, stops the run when a member of it dies, hangs or
// cannot write, and once the recorder has every frame writes the run folder's summary. One object a run attempt
// (run_attempt, distributed.cpp); its phases in lockstep_phases.cpp, what it hears and how it stops in
// lockstep_master.cpp.
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "checkpoint.hpp"
#include "events.h"
#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/participant.hpp"
#include "landsim/dds/readiness.hpp"
#include "lockstep.h"
#include "processes.hpp"
#include "run.h"
#include "run_plan.hpp"
#include "run_registry.hpp"
#include "service_logs.hpp"
#include "vehicle.h"

namespace landsim::orchestrator {

class LockstepMaster {
 public:
  // service_died: set when the run ends on a service that died (run_distributed restarts it: --restart-failed).
  LockstepMaster(const sim::Scenario& s, const DistributedOptions& o, const RunPlan& plan, RunCheckpoints& checkpoints,
                 bool& service_died);
  // The process exit code: 0, 3 (a vehicle diverged), 4 (a service died or the run failed).
  int run();

 private:
  using Clock = std::chrono::steady_clock;
  struct Progress {
    long step = -1;  // the last step whose state is out (the plant's Progress)
    bool ended = false;
  };

  // The phases, in turn (lockstep_phases.cpp); each but the last gives an exit code when the run stops in it.
  std::optional<int> start_services();  // 0. the domain ours, the services started
  std::optional<int> await_ready();     // 1. every service ready, our endpoints matched
  void send_run_config();
  std::optional<int> grant_until_end();  // 2. steps granted until every vehicle has ended
  long slowest_running() const;          // the step of the slowest vehicle not ended (past the last: none)
  bool grant(long slowest, bool checkpoint_moved);  // a grant written when due; true when one was
  std::optional<int> await_recorder();  // 3. every frame recorded, every summary in
  int finish();                         //    the services stopped, the run folder's summary written

  // What it hears and how it stops (lockstep_master.cpp).
  void watch();  // the roster's notices, under the lock
  void take();   // everything that arrived, under the lock
  bool dead();   // a dead child, a member gone, a failed write: the run stops (failure_ says why)
  void stop(const std::string& reason);
  void collect_logs(std::chrono::seconds limit);
  int fail(const std::string& why, const std::vector<std::string>& hints = {});
  std::vector<landsim::dds::Role> not_ready(const std::vector<landsim::dds::Role>& roles) const;
  bool all_ready() const;  // under the lock

  const sim::Scenario& s_;
  const DistributedOptions& o_;
  const RunPlan& plan_;
  RunCheckpoints& checkpoints_;
  bool& service_died_;
  landsim::dds::Participant p_;
  landsim::dds::Writer<landsim::msg::StepGrant> grants_;
  landsim::dds::Writer<landsim::msg::RunConfig> config_;
  landsim::dds::Reader<landsim::msg::VehicleStep, landsim::msg::Progress> steps_;
  landsim::dds::Reader<landsim::msg::VehicleEnd> ends_;
  landsim::dds::Reader<landsim::msg::Event> events_;
  landsim::dds::Reader<landsim::msg::Summary> summaries_;
  std::optional<landsim::dds::Reader<landsim::msg::ServiceLog>> logs_;  // over hosts
  std::optional<LogCollector> host_logs_;
  std::optional<landsim::dds::Readiness> own_;  // once every endpoint is made

  std::string gone_;  // a member of the run that is gone, or a second orchestrator that is us: why
  long culprit_ = 0;  // the pid of a member that stopped answering
  Processes children_;
  std::optional<RunRegistry> registry_;  // from the first grant: `landsim runs` lists the run
  Clock::time_point start_;
  // The roles that announced ready, each with the vehicles of its ready services (none: one serves them all).
  std::map<std::string, std::optional<std::set<unsigned>>> ready_;
  std::map<unsigned, Progress> progress_;
  std::map<unsigned, landsim::msg::Summary> summary_;
  bool recorded_ = false;
  std::string failure_;
  std::string write_failed_, failed_writer_;  // a "write_failed" event: the file and the reason, and its service
  bool solving_ = false;  // trajopt solves the runway vehicles' desired trajectories before the autopilot is ready
  Clock::time_point run_start_;  // the first grant's time
  long granted_ = -1;
};

}  // namespace landsim::orchestrator
