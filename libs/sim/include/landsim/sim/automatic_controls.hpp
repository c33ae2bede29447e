#pragma once
// The autopilot's part of frame k (DESIGN data flow step 3): one vehicle's automatic controls from its
// ControlInputs, in one automatic mode — open loop, the holds, the runway autoland (SPEC §5–§7), the ship approach
// (§14), or the deck landing (the ship approach, then the autoland in the deck's axes: docs/ship-landing.md) — plus
// the scenario's open-loop script. Built at step 0 from what the topics give: the loops designed at the state and
// trim controls of step 0, in the air the aircraft was trimmed in.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "landsim/control/capture_path.hpp"
#include "landsim/sim/control_inputs.hpp"

namespace landsim::sim {

// The desired trajectory of an anthropocentric autoland (SPEC §13): the pilot's flare and, on a runway, his §11
// capture — solved once per run (by landsim-trajopt in a distributed run, by the library in process).
struct DesiredTrajectory {
  control::FlareLaw flare;
  std::optional<control::CapturePath> capture;
};
// The library's is sim::solve_desired_trajectory (desired_trajectory.hpp); a distributed run's autopilot asks trajopt.
using DesiredTrajectorySolver = std::function<DesiredTrajectory(const Vehicle& as_flown)>;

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
