#pragma once
// The pilot's part of frame k (DESIGN data flow step 3, SPEC §9, §13): what the modelled pilot does from his
// ControlInputs, at every step; the first step he is engaged he takes the controls over from those flown
// (LandingPilot::take_over). Built at step 0: his trims are made in the nominal air of his landing.
#include <optional>

#include "landsim/pilot/landing_pilot.hpp"
#include "landsim/sim/control_inputs.hpp"

namespace landsim::sim {

class PilotControls {
 public:
  PilotControls(const Scenario& s, const Vehicle& v);
  Controls step(const ControlInputs& in);

 private:
  const Scenario& s_;
  const Vehicle& v_;
  std::optional<pilot::LandingPilot> pilot_;
  bool flying_ = false;
};

}  // namespace landsim::sim
