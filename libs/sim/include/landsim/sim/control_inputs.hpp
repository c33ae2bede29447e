#pragma once
// What a control source is given at step k (docs/architecture.md "Processes and data flow" step 3,
// docs/topic-contract.md): every quantity from the role that owns it — the state and the controls flown over frame k −
// 1 from the plant (VehicleState), the air at the vehicle from the atmosphere (AirData), the ship from the ship
// (ShipState), and whether this source flies frame k (the plant's arbitration). The in-process runner fills it from the
// same step functions.
#include <optional>

#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/control/autoland.hpp"
#include "landsim/ship/ship.hpp"
#include "landsim/sim/scenario.hpp"

namespace landsim::sim {

struct ControlInputs {
  long step = 0;
  double t = 0;
  State x = State::Zero();
  Controls flown = Controls::Zero();  // u_{k−1} as flown (the trim's at step 0): the measured ny is the last frame's
  atmosphere::AirData air;
  std::optional<ship::ShipState> ship;  // with the scenario's ship
  bool engaged = false;                 // this source flies frame k
};

// The measurement of step k in world axes: ground velocity, air data and ny of the state with the flown controls.
control::AutolandMeasurement measure(const Scenario& s, const Vehicle& v, const ControlInputs& in);

// The vehicle as its control sources fly it: for a deck landing, its nominal air over the deck (Vehicle::nominal_wind)
// taken from the ship's state at step 0 (the ship's topic), not from the scenario's ship.
Vehicle as_flown(const Vehicle& v, const ControlInputs& first);

}  // namespace landsim::sim
