#pragma once
// The plant's state at checkpoint boundary K (docs/runtime.md "Checkpoint and resume"): every vehicle has flown
// every frame before K and published no state of step K — or its run has ended, and how. It is the run's account of
// what exists before K: the orchestrator resumes its progress from it, and the control sources and the recorder know
// from it which steps they must have answered or received before they write their own state.
#include <optional>
#include <string>
#include <vector>

#include "landsim/sim/arbiter.hpp"
#include "landsim/sim/vehicle_result.hpp"

namespace landsim::sim {

struct PlantVehicleCheckpoint {
  int vehicle = 1;
  long step = 0;         // K: the next state to publish (when not done)
  State x = State::Zero();
  Controls flown = Controls::Zero();  // over frame K − 1
  std::string mode;      // the autoland's after step K − 1 ("" none)
  ControlRole engaged = ControlRole::kAutopilot;  // the arbiter's, of frame K − 1
  std::optional<double> takeover_time;
  bool done = false;     // the vehicle's run ended before K: then its end
  long end_step = 0;
  double end_t = 0;
  EndReason end_reason = EndReason::kEndTime;
  std::string end_message;

  // The last step of this vehicle with a state before the boundary (a touchdown state included), and the last one
  // that its air and controls answered (a touchdown state is answered by none).
  long last_state_step() const { return done ? end_step : step - 1; }
  long last_answered_step() const { return done && end_reason == EndReason::kTouchdown ? end_step - 1 : last_state_step(); }
};

struct PlantCheckpoint {
  long boundary = 0;  // K
  std::vector<PlantVehicleCheckpoint> vehicles;
  const PlantVehicleCheckpoint* vehicle(int id) const;  // nullptr when this plant does not fly it
};

void write_plant_checkpoint(const std::string& path, const PlantCheckpoint& c);
PlantCheckpoint read_plant_checkpoint(const std::string& path);  // InputError naming file, line, field

// The files of boundary K in a run folder: <run>/checkpoints/<K>/, each service's <name>.state in it.
std::string checkpoint_folder(const std::string& run_folder, long boundary);

}  // namespace landsim::sim
