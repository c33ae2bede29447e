#pragma once
// One vehicle in landsim-plant, and its state at a checkpoint boundary (docs/runtime.md "Checkpoint and resume").
#include <map>
#include <memory>
#include <optional>

#include "landsim/airframe/plant.hpp"
#include "landsim/dds/step_join.hpp"
#include "landsim/sim/arbiter.hpp"
#include "landsim/sim/plant_checkpoint.hpp"
#include "service_scenario.hpp"

namespace landsim::services {

struct VehicleRun {
  const sim::Vehicle* v;
  std::unique_ptr<airframe::Plant> plant;
  std::unique_ptr<sim::Arbiter> arbiter;
  State x;
  Controls flown;                              // over the frame before
  std::optional<control::AutolandMode> mode;   // the autopilot's, after the step before
  sim::ControlRole engaged = sim::ControlRole::kAutopilot;  // of step k
  long k = 0;              // the step whose state was last published
  bool started = false;    // x and flown hold the initial condition
  bool published = false;  // state k is out
  bool done = false;
  sim::PlantVehicleCheckpoint end;  // its end_* fields, once done
  landsim::dds::StepJoin<landsim::msg::AirData, landsim::msg::Controls> inputs;
};

// At boundary K: every vehicle has flown frame K − 1 and not published state K, or its run has ended.
inline bool at_boundary(const std::map<unsigned, VehicleRun>& runs, long boundary) {
  for (const auto& [id, r] : runs)
    if (!r.done && !(r.started && r.k == boundary && !r.published)) return false;
  return true;
}

inline sim::PlantCheckpoint checkpoint_of(const std::map<unsigned, VehicleRun>& runs, long boundary) {
  sim::PlantCheckpoint c;
  c.boundary = boundary;
  for (const auto& [id, r] : runs) {
    sim::PlantVehicleCheckpoint v = r.end;
    v.vehicle = r.v->id;
    v.step = r.k;
    v.x = r.x;
    v.flown = r.flown;
    v.mode = r.mode ? control::to_string(*r.mode) : "";
    v.engaged = r.arbiter->engaged();
    v.takeover_time = r.arbiter->takeover_time();
    v.done = r.done;
    c.vehicles.push_back(v);
  }
  return c;
}

// Each vehicle as it was at the checkpoint (a vehicle this plant flies that the checkpoint lacks is an error).
inline void restore(std::map<unsigned, VehicleRun>& runs, const sim::PlantCheckpoint& c, const std::string& file) {
  for (auto& [id, r] : runs) {
    const sim::PlantVehicleCheckpoint* v = c.vehicle(r.v->id);
    if (!v) throw std::runtime_error(file + ": no vehicle " + std::to_string(r.v->id));
    r.k = v->step;
    r.x = v->x;
    r.flown = v->flown;
    r.mode = sim::autoland_mode(v->mode);
    r.engaged = v->engaged;
    r.arbiter->restore(v->engaged, v->takeover_time);
    r.started = true;
    r.published = false;
    r.done = v->done;
    r.end = *v;
  }
}

}  // namespace landsim::services
