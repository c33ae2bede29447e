#pragma once
// The service topology (docs/architecture.md "The topic contract"): which role writes and which reads each topic of a
// run, in one table (src/topology.cpp). What a run has follows from its scenario (services/common/run_topology.hpp: a
// ship, a pilot, an anthropocentric vehicle); readiness (readiness.hpp), the orchestrator's process list and the table
// of docs/topic-contract.md are derived from it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace landsim::dds {

// host: `landsim host` of a run spread over hosts (docs/deployment.md), which supervises its host's services; not a
// service of the run's topology.
enum class Role { orchestrator, plant, atmosphere, ship, autopilot, pilot, recorder, trajopt, host };
enum class Direction { write, read };

const char* role_name(Role r);  // "plant"; the service is build/bin/landsim-<name> (the orchestrator: landsim)
std::optional<Role> role_named(std::string_view name);
const char* direction_name(Direction d);  // "writes", "reads"
std::vector<Role> every_service();        // every role but the orchestrator and the host, in the table's order

// What of a scenario decides who takes part in its run.
struct RunShape {
  bool ship = false;             // the scenario has a ship: landsim-ship, ship_state
  bool pilot = false;            // some vehicle has a pilot: landsim-pilot
  bool anthropocentric = false;  // some vehicle flies the pilot's desired trajectory: landsim-trajopt, its requests
  bool regulator = false;        // some pilot flies the §11 regulator after a takeover (issue 17): trajopt, his requests
  bool moving_deck = false;      // some vehicle lands on the deck of a ship in a seaway (issue 17): the plant reads the ship
  bool hosts = false;            // spread over hosts (a deployment with services elsewhere): their `landsim host`s, logs
};

// One row of the table that holds in a run: `role` writes (or reads) `topic` (the DDS name, "landsim/controls").
struct Flow {
  Role role;
  Direction direction;
  const char* topic;
};

class Topology {
 public:
  // vehicles: the run's vehicle ids. Readiness waits until the owners of a role it needs cover them (services that
  // split the vehicles between them with --vehicles: docs/deployment.md); none: one owner of the role is enough.
  explicit Topology(const RunShape& shape = {}, std::vector<unsigned> vehicles = {});

  const RunShape& shape() const { return shape_; }
  const std::vector<unsigned>& vehicles() const { return vehicles_; }
  // The run's roles in the table's order (the orchestrator first); services(): without the orchestrator and hosts.
  const std::vector<Role>& roles() const { return roles_; }
  std::vector<Role> services() const;
  bool has(Role r) const;
  // The rows of the table that hold in this run.
  const std::vector<Flow>& flows() const { return flows_; }
  // What `role` writes (or reads) in this run.
  std::vector<std::string> topics(Role role, Direction d) const;
  // The roles of this run that write (or read) `topic`.
  std::vector<Role> roles_on(std::string_view topic, Direction d) const;
  // Whom an endpoint of `role` on `topic` is matched with: the other roles of this run at the other end (a writer's
  // readers, a reader's writers). Readiness waits for them, for every vehicle.
  std::vector<Role> peers(Role role, Direction d, std::string_view topic) const;
  // Whether the table has the row in some run (a process's endpoint that is not there is a mistake).
  static bool in_table(Role role, Direction d, std::string_view topic);

 private:
  RunShape shape_;
  std::vector<unsigned> vehicles_;
  std::vector<Role> roles_;
  std::vector<Flow> flows_;
};

}  // namespace landsim::dds
