#pragma once
// The autopilot's part of frame k (docs/architecture.md "Processes and data flow" step 3): one vehicle's automatic
// controls from its ControlInputs, in one automatic mode — open loop, the holds, the runway autoland
// (docs/specification.md §5–§7), the ship approach (§14), or the deck landing (the ship approach, then the autoland in
// the deck's axes: docs/ship-landing.md) — plus the scenario's open-loop script. Built at step 0 from what the topics
// give: the loops designed at the state and trim controls of step 0, in the air the aircraft was trimmed in.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "landsim/control/desired_trajectory.hpp"
#include "landsim/sim/control_inputs.hpp"

namespace landsim::sim {

// The desired trajectory of an anthropocentric autoland (docs/specification.md §13, control::DesiredTrajectory), solved
// once per run: in process by the library (desired_trajectory.hpp's desired_trajectory_solver), in a distributed run by
// landsim-trajopt on the autopilot's request.
using DesiredTrajectorySolver = std::function<control::DesiredTrajectory(const Vehicle& as_flown)>;

class AutomaticMode;

class AutomaticControls {
 public:
  AutomaticControls(const Scenario& s, const Vehicle& v, DesiredTrajectorySolver desired);
  ~AutomaticControls();
  AutomaticControls(AutomaticControls&&) noexcept;

  Controls step(const ControlInputs& in);
  // The autoland's mode after the last step (none before an autoland flies: open loop, holds, the ship approach).
  std::optional<control::AutolandMode> mode() const;
  std::vector<control::ModeChange> take_mode_changes();

 private:
  const Scenario& s_;
  const Vehicle& v_;
  DesiredTrajectorySolver desired_;
  std::unique_ptr<const Vehicle> flown_vehicle_;  // as_flown, from step 0 (the modes keep a reference)
  std::unique_ptr<AutomaticMode> mode_;   // from step 0
};

}  // namespace landsim::sim
