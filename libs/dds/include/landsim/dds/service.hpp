#pragma once
// What every service of a run shares (docs/architecture.md "Processes"): its command line (domain, scenario, name), the
// participant, the orchestrator's step grants and stop, events, and the start-up handshake: a service
// announces "ready" once its endpoints have matched the peers the run's topology gives them (readiness.hpp),
// and the orchestrator grants the first step only when every service is ready. A service leaves when the run's
// orchestrator is gone (its DDS lease ran out or it left without a stop: docs/topic-contract.md "Ownership and liveness"), and stands
// down when it finds itself a second claimant of its role; exit_code() then says so.
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/process_watch.hpp"
#include "landsim/dds/topology.hpp"

namespace landsim::dds {

struct ServiceOptions {
  int domain = 0;
  std::string scenario;  // the scenario file the run was started with
  std::string name;      // the process's name in events and messages
  std::string out;       // the run folder (for the services that write files)
  std::string vehicles;  // the vehicle ids this process serves, "1,2" (empty: all)
  std::string run;       // the run id (empty: the run of the domain's orchestrator)
  std::string secure;    // a secure run's certificates folder (docs/security.md); empty: no DDS Security
  Role role = Role::plant;  // what the process is in the run's topology
  std::string resume;    // a checkpoint folder to start from (docs/runtime.md "Checkpoint and resume")
  std::string replay;    // a run folder whose recording stands in for this service's output (the ship: docs/recording.md)
};

// --domain N --scenario FILE [--name NAME] [--out DIR] [--vehicles 1,2] [--run ID] [--resume DIR] [--secure DIR]
// [--replay RUN_DIR] (the ship only); exits
// with a usage message on bad arguments. `role` is the service's role name (topology.hpp), and its default --name.
ServiceOptions parse_service_options(int argc, char** argv, const std::string& role);

class Service {
 public:
  explicit Service(const ServiceOptions& options);

  Participant& participant() { return participant_; }
  const ServiceOptions& options() const { return options_; }

  // Publishes an event (vehicle 0 = the run).
  void event(unsigned vehicle, long long step, double t, const std::string& kind, const std::string& text);
  // Waits until the run's orchestrator reads the events (it may not have matched yet: a failure at the start; the
  // events are kept for a late reader) and every reader has acknowledged them — a last event before the process
  // leaves. False when that took longer than `timeout` (each).
  bool events_reach_orchestrator(std::chrono::milliseconds timeout);
  // The orchestrator's grants as they arrive (the recorder's topic recording taps them: docs/recording.md).
  Reader<landsim::msg::StepGrant>& grants() { return grants_; }
  // Checks this process's endpoints against the run's topology (throws naming a mismatch), waits until they have
  // matched their peers or the run stops, then publishes the "ready" event (text: the role, then its --vehicles if given: "plant 1,2"). A service waits as
  // long as it takes (one started by hand waits for the run); it says every 10 s what it is waiting for.
  void announce_ready(const Topology& run);

  // Waits until ready() holds or the run stops (a stop grant or a signal); returns false when stopping.
  // ready() runs with the participant's lock held: it may move samples out of readers' pending queues.
  bool wait(const std::function<bool()>& ready);
  // The service's loop (Participant::serve): turn() each time ready() holds, until turn() returns false or the run
  // stops; with on_arrival, on the middleware's thread of the sample that made it hold (a turn that never waits).
  void serve(const std::function<bool()>& ready, const std::function<bool()>& turn, bool on_arrival);
  // The latest step_max granted (−1 before the first grant); only with the lock held, i.e. inside wait().
  long long granted() const { return step_max_; }
  bool stopping() const { return stop_ || stop_requested(); }
  const std::string& stop_reason() const { return stop_reason_; }
  // 0, or why the service left on its own: 5 its orchestrator is gone, 6 another process owns its role.
  int exit_code() const { return exit_code_; }
  // The checkpoint asked for by the latest grant (docs/runtime.md "Checkpoint and resume"): its boundary K (≤ 0: none)
  // and whether the plant's state at K is written; only with the lock held. checkpointed(K) answers (an event).
  long long checkpoint() const { return checkpoint_; }
  bool checkpoint_sealed() const { return sealed_; }
  void checkpointed(long long boundary) { event(0, boundary, 0.0, "checkpointed", role_name(options_.role)); }

 private:
  void take_grants();
  void on_notice(const Notice& n);  // with the participant's lock held
  void leave(int code, const std::string& why);  // with the participant's lock held
  void watch_orchestrator();  // with the participant's lock held
  ServiceOptions options_;
  Participant participant_;
  Reader<landsim::msg::StepGrant> grants_;
  Writer<landsim::msg::Event> events_;
  ProcessWatch orchestrator_watch_;  // this host's orchestrator (started by hand or not: process_watch.hpp)
  long orchestrator_watched_ = 0;   // the pid the watch was tried on
  long long step_max_ = -1;
  bool stop_ = false;
  std::string stop_reason_;
  int exit_code_ = 0;
  long long checkpoint_ = 0;
  bool sealed_ = false;
};

}  // namespace landsim::dds
