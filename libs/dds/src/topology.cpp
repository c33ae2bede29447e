#include "landsim/dds/topology.hpp"

#include <algorithm>
#include <iterator>

#include "landsim/dds/topics.hpp"

namespace landsim::dds {

namespace {

namespace msg = landsim::msg;

// When a role takes part in a run, or a row of the table holds.
enum class When { always, ship, pilot, anthropocentric, regulator, optimizer, hosts, moving_deck };

bool holds(When w, const RunShape& s) {
  switch (w) {
    case When::always: return true;
    case When::ship: return s.ship;
    case When::pilot: return s.pilot;
    case When::anthropocentric: return s.anthropocentric;
    case When::regulator: return s.regulator;
    case When::optimizer: return s.anthropocentric || s.regulator;  // landsim-trajopt takes part
    case When::hosts: return s.hosts;
    case When::moving_deck: return s.moving_deck;
  }
  return false;
}

struct RoleEntry {
  Role role;
  const char* name;
  When when;
};

// Every role, in the order a run lists them (and the orchestrator starts them).
constexpr RoleEntry kRoles[] = {
    {Role::orchestrator, "orchestrator", When::always},
    {Role::plant, "plant", When::always},
    {Role::atmosphere, "atmosphere", When::always},
    {Role::ship, "ship", When::ship},
    {Role::autopilot, "autopilot", When::always},
    {Role::pilot, "pilot", When::pilot},
    {Role::recorder, "recorder", When::always},
    {Role::trajopt, "trajopt", When::optimizer},
    {Role::host, "host", When::hosts},
};

struct Row {
  Role role;
  Direction direction;
  const char* topic;
  When when;
};

constexpr auto W = Direction::write;
constexpr auto R = Direction::read;
constexpr const char* kGrant = Topic<msg::StepGrant>::name;
constexpr const char* kState = Topic<msg::VehicleState>::name;
constexpr const char* kControls = Topic<msg::Controls>::name;
constexpr const char* kEnd = Topic<msg::VehicleEnd>::name;
constexpr const char* kAir = Topic<msg::AirData>::name;
constexpr const char* kShip = Topic<msg::ShipState>::name;
constexpr const char* kEvent = Topic<msg::Event>::name;
constexpr const char* kConfig = Topic<msg::RunConfig>::name;
constexpr const char* kSummary = Topic<msg::Summary>::name;
constexpr const char* kRequest = Topic<msg::OptimizationRequest>::name;
constexpr const char* kReply = Topic<msg::OptimizationReply>::name;
constexpr const char* kLog = Topic<msg::ServiceLog>::name;
// The lockstep's batches (issue 14, docs/topic-contract.md "Batches"); the per-vehicle topics above are the
// consumers' view of the same samples: written, read by no process of the run.
constexpr const char* kStates = Topic<msg::VehicleStateBatch>::name;
constexpr const char* kControlsBatch = Topic<msg::ControlsBatch>::name;
constexpr const char* kAirBatch = Topic<msg::AirDataBatch>::name;
constexpr const char* kShipBatch = Topic<msg::ShipStateBatch>::name;
constexpr const char* kProgress = Topic<msg::Progress>::name;

// The table (docs/architecture.md "The topic contract"; rendered in docs/topic-contract.md "Who reads and writes
// what"). Every service writes `event` (its ready, and what happens) and reads `step_grant` (the window, and the run's
// stop): libs/dds's Service has both.
constexpr Row kTable[] = {
    {Role::orchestrator, W, kGrant, When::always},
    {Role::orchestrator, W, kConfig, When::always},
    {Role::orchestrator, R, kProgress, When::always},  // the window's grants
    {Role::orchestrator, R, kEnd, When::always},
    {Role::orchestrator, R, kEvent, When::always},
    {Role::orchestrator, R, kSummary, When::always},
    {Role::orchestrator, R, kLog, When::hosts},  // into the run folder

    {Role::plant, W, kStates, When::always},
    {Role::plant, W, kState, When::always},  // the consumers' view
    {Role::plant, W, kProgress, When::always},
    {Role::plant, W, kEnd, When::always},
    {Role::plant, W, kEvent, When::always},
    {Role::plant, R, kAirBatch, When::always},
    {Role::plant, R, kControlsBatch, When::always},
    {Role::plant, R, kShipBatch, When::moving_deck},  // the deck's surface at each step (issue 17)
    {Role::plant, R, kGrant, When::always},

    {Role::atmosphere, W, kAirBatch, When::always},
    {Role::atmosphere, W, kAir, When::always},  // the consumers' view
    {Role::atmosphere, W, kEvent, When::always},
    {Role::atmosphere, R, kStates, When::always},
    {Role::atmosphere, R, kGrant, When::always},

    {Role::ship, W, kShipBatch, When::always},
    {Role::ship, W, kShip, When::always},  // the consumers' view
    {Role::ship, W, kEvent, When::always},
    {Role::ship, R, kGrant, When::always},

    {Role::autopilot, W, kControlsBatch, When::always},
    {Role::autopilot, W, kControls, When::always},  // the consumers' view
    {Role::autopilot, W, kEvent, When::always},
    {Role::autopilot, W, kRequest, When::anthropocentric},  // the desired trajectory, solved once per run
    {Role::autopilot, R, kStates, When::always},
    {Role::autopilot, R, kAirBatch, When::always},
    {Role::autopilot, R, kShipBatch, When::ship},
    {Role::autopilot, R, kReply, When::anthropocentric},
    {Role::autopilot, R, kGrant, When::always},

    {Role::pilot, W, kControlsBatch, When::always},
    {Role::pilot, W, kControls, When::always},  // the consumers' view
    {Role::pilot, W, kEvent, When::always},
    {Role::pilot, W, kRequest, When::regulator},  // the §11 regulator's plan at a takeover (issue 17)
    {Role::pilot, R, kStates, When::always},
    {Role::pilot, R, kAirBatch, When::always},
    {Role::pilot, R, kShipBatch, When::ship},
    {Role::pilot, R, kReply, When::regulator},
    {Role::pilot, R, kGrant, When::always},

    {Role::recorder, W, kSummary, When::always},
    {Role::recorder, W, kEvent, When::always},
    {Role::recorder, R, kStates, When::always},
    {Role::recorder, R, kAirBatch, When::always},
    {Role::recorder, R, kControlsBatch, When::always},
    {Role::recorder, R, kEnd, When::always},
    {Role::recorder, R, kShipBatch, When::always},  // every run topic: the ship's when there is one
    {Role::recorder, R, kEvent, When::always},
    {Role::recorder, R, kGrant, When::always},
    // … and for the recording of every topic (docs/recording.md):
    {Role::recorder, R, kConfig, When::always},
    {Role::recorder, R, kRequest, When::optimizer},
    {Role::recorder, R, kReply, When::optimizer},
    {Role::recorder, R, kLog, When::hosts},

    {Role::trajopt, W, kReply, When::always},
    {Role::trajopt, W, kEvent, When::always},
    {Role::trajopt, R, kRequest, When::always},
    {Role::trajopt, R, kGrant, When::always},

    {Role::host, W, kLog, When::always},  // its services' logs
};

const RoleEntry& entry(Role r) {
  return *std::find_if(std::begin(kRoles), std::end(kRoles), [&](const RoleEntry& e) { return e.role == r; });
}

}  // namespace

const char* role_name(Role r) { return entry(r).name; }

std::optional<Role> role_named(std::string_view name) {
  for (const auto& e : kRoles)
    if (name == e.name) return e.role;
  return std::nullopt;
}

const char* direction_name(Direction d) { return d == Direction::write ? "writes" : "reads"; }

std::vector<Role> every_service() {
  std::vector<Role> out;
  for (const auto& e : kRoles)
    if (e.role != Role::orchestrator && e.role != Role::host) out.push_back(e.role);
  return out;
}

Topology::Topology(const RunShape& shape, std::vector<unsigned> vehicles) : shape_(shape), vehicles_(std::move(vehicles)) {
  for (const auto& e : kRoles)
    if (holds(e.when, shape)) roles_.push_back(e.role);
  for (const auto& row : kTable)
    if (has(row.role) && holds(row.when, shape)) flows_.push_back({row.role, row.direction, row.topic});
}

std::vector<Role> Topology::services() const {
  std::vector<Role> out;
  for (Role r : roles_)
    if (r != Role::orchestrator && r != Role::host) out.push_back(r);
  return out;
}

bool Topology::has(Role r) const { return std::find(roles_.begin(), roles_.end(), r) != roles_.end(); }

std::vector<std::string> Topology::topics(Role role, Direction d) const {
  std::vector<std::string> out;
  for (const auto& f : flows_)
    if (f.role == role && f.direction == d) out.emplace_back(f.topic);
  return out;
}

std::vector<Role> Topology::roles_on(std::string_view topic, Direction d) const {
  std::vector<Role> out;
  for (const auto& f : flows_)
    if (f.topic == topic && f.direction == d) out.push_back(f.role);
  return out;
}

std::vector<Role> Topology::peers(Role role, Direction d, std::string_view topic) const {
  std::vector<Role> out;
  for (Role r : roles_on(topic, d == Direction::write ? Direction::read : Direction::write))
    if (r != role) out.push_back(r);
  return out;
}

bool Topology::in_table(Role role, Direction d, std::string_view topic) {
  return std::any_of(std::begin(kTable), std::end(kTable),
                     [&](const Row& r) { return r.role == role && r.direction == d && r.topic == topic; });
}

}  // namespace landsim::dds
