#pragma once
// The pilot's part of frame k (docs/architecture.md "Processes and data flow" step 3, docs/specification.md §9, §13):
// what the modelled pilot does from his ControlInputs, at every step; the first step he is engaged he takes the
// controls over from those flown (LandingPilot::take_over). Built at step 0: his trims are made in the nominal air of
// his landing. With `capture: regulator` (issue 17) a takeover above his regulator floor flies the §11 regulator's
// plan, which `regulator` solves from the state of the takeover (pilot_regulator.hpp), over its horizon, and then his
// models, the throttle lever taken where the plan left it.
#include <optional>

#include "landsim/pilot/landing_pilot.hpp"
#include "landsim/sim/control_inputs.hpp"
#include "landsim/sim/pilot_regulator.hpp"

namespace landsim::sim {

class PilotControls {
 public:
  // regulator: needed only by a pilot with capture: regulator (std::logic_error at such a takeover without one).
  PilotControls(const Scenario& s, const Vehicle& v, RegulatorSolver regulator = {});
  Controls step(const ControlInputs& in);

 private:
  const Scenario& s_;
  const Vehicle& v_;
  RegulatorSolver regulator_;
  std::optional<pilot::LandingPilot> pilot_;
  bool flying_ = false;
  std::optional<pilot::RegulatorPlan> plan_;  // flying the §11 regulator
};

}  // namespace landsim::sim
