#pragma once
// When a process of a run is ready (docs/runtime.md "Start, readiness, shutdown"), derived from the topology: each
// of its writers has matched one reader per other role of the run that reads the topic, each reader one writer per
// other role that writes it (discovery is asymmetric, and a volatile reader that matches late misses what came
// before). A match counts only with the owner of the peer role in the run's roster (roster.hpp): a foreign reader or
// a second claimant of a role makes nobody ready. Where the run's vehicles are known (RunShape::vehicles), the owners
// matched must together serve every vehicle the process serves (plants that split the vehicles between them: each
// autopilot waits for both). The process's endpoints are checked against the table first: one the table does not give its role, or
// one the table gives that it lacks, is a mistake in the code or in the table, named at start-up.
#include <string>
#include <vector>

#include "landsim/dds/endpoint.hpp"
#include "landsim/dds/roster.hpp"
#include "landsim/dds/topology.hpp"

namespace landsim::dds {

class Readiness {
 public:
  // Throws std::logic_error naming the endpoint that does not agree with the table.
  Readiness(const std::vector<const Endpoint*>& endpoints, Role role, const Topology& run, const Roster& roster);

  // Every endpoint has matched the owners of its peer roles; with the participant's lock held, as waiting_for().
  bool matched() const;
  // What is still missing, "landsim/ship_state: 1 of 3 readers (autopilot, pilot, recorder)"; empty when matched.
  std::string waiting_for() const;

 private:
  struct Need {
    const Endpoint* endpoint;
    std::vector<Role> peers;
  };
  std::vector<Role> missing(const Need& n) const;
  std::vector<Need> needs_;
  const Roster& roster_;
  std::vector<unsigned> vehicles_;  // the vehicles this process serves, that its peers must cover (empty: any owner)
};

}  // namespace landsim::dds
