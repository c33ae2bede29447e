#pragma once
// What every service of a run shares (DESIGN "Processes"): its command line (domain, scenario, name), the
// participant, the orchestrator's step grants and stop, events, and the start-up handshake: a service
// announces "ready" once its endpoints have matched the peers the run's topology gives them (readiness.hpp),
// and the orchestrator grants the first step only when every service is ready.
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/topology.hpp"

namespace landsim::dds {

struct ServiceOptions {
  int domain = 0;
  std::string scenario;  // the scenario file the run was started with
  std::string name;      // the process's name in events and messages
  std::string out;       // the run folder (for the services that write files)
  std::string vehicles;  // the vehicle ids this process serves, "1,2" (empty: all)
  std::string secure;    // a secure run's certificates folder (docs/security.md); empty: no DDS Security
  Role role = Role::plant;  // what the process is in the run's topology
};

// --domain N --scenario FILE [--name NAME] [--out DIR] [--vehicles 1,2] [--secure DIR]; exits with a usage message on bad
// arguments. `role` is the service's role name (topology.hpp), and its default --name.
ServiceOptions parse_service_options(int argc, char** argv, const std::string& role);

class Service {
 public:
  explicit Service(const ServiceOptions& options);

  Participant& participant() { return participant_; }
  const ServiceOptions& options() const { return options_; }

  // Publishes an event (vehicle 0 = the run).
  void event(unsigned vehicle, long long step, double t, const std::string& kind, const std::string& text);
  // Checks this process's endpoints against the run's topology (throws naming a mismatch), waits until they have
  // matched their peers or the run stops, then publishes the "ready" event (text: the role). A service waits as
  // long as it takes (one started by hand waits for the run); it says every 10 s what it is waiting for.
  void announce_ready(const Topology& run);

  // Waits until ready() holds or the run stops (a stop grant or a signal); returns false when stopping.
  // ready() runs with the participant's lock held: it may move samples out of readers' pending queues.
  bool wait(const std::function<bool()>& ready);
  // The latest step_max granted (−1 before the first grant); only with the lock held, i.e. inside wait().
  long long granted() const { return step_max_; }
  bool stopping() const { return stop_ || stop_requested(); }
  const std::string& stop_reason() const { return stop_reason_; }

 private:
  void take_grants();
  ServiceOptions options_;
  Participant participant_;
  Reader<landsim::msg::StepGrant> grants_;
  Writer<landsim::msg::Event> events_;
  long long step_max_ = -1;
  bool stop_ = false;
  std::string stop_reason_;
};

}  // namespace landsim::dds
