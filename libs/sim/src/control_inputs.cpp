#include "landsim/sim/control_inputs.hpp"

#include "landsim/airframe/touchdown.hpp"
#include "landsim/ship/deck_axes.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

control::AutolandMeasurement measure(const Scenario& s, const Vehicle& v, const ControlInputs& in) {
  const auto e = evaluation(s, v, in.x, in.flown, in.air);
  return {in.t, in.x, e.xdot.segment<3>(kXg), e.airspeed, e.alpha_fuselage, e.beta, e.normal_load_factor,
          airframe::main_gear_height(in.x, s.aircraft)};
}

Vehicle as_flown(const Vehicle& v, const ControlInputs& first) {
  Vehicle flown = v;
  if (v.lands_on_deck()) {
    if (!first.ship) throw std::runtime_error(v.name + ": a deck landing needs the ship's state (ship_state)");
    flown.nominal_wind = ship::air_over_deck(*first.ship);
  }
  return flown;
}

}  // namespace landsim::sim
