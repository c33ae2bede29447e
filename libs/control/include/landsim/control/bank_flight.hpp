#pragma once
// Level flight on a bank command (docs/specification.md §6, §7): altitude and airspeed held by the holds, the bank by
// the roll channel of [R] with its rate and acceleration limits, the turn coordinated by the rudder — what the
// localizer-capture tests and the ship approach (ship_approach.hpp) fly their lateral guidance with.
#include "landsim/control/holds.hpp"
#include "landsim/control/roll_channel.hpp"

namespace landsim::control {

class BankFlight {
 public:
  // trim: the controls at the start (the holds' references); roll: the aircraft's roll-rate plant (design_autopilot).
  BankFlight(const RollRatePlant& roll, const Controls& trim, double height, double airspeed, double frame);

  // The controls of this frame from the measurement, the sideslip (rad) and the bank command (rad); advances the loops.
  Controls controls(const Measurement& m, double beta, double bank_command);
  // The roll channel's state, for a hand-over to another law that goes on with it (the deck landing's autoland).
  const RollChannel& roll_channel() const { return roll_; }

 private:
  Holds holds_;
  RollChannel roll_;
  double trim_rudder_;
};

}  // namespace landsim::control
