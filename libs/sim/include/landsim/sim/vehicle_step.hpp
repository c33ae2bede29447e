#pragma once
// What every step function of one vehicle evaluates, shared by the in-process runner and the services
// (docs/architecture.md "Time: lockstep"): the airframe at a state in the air data of its step, the derived outputs
// recorded with a state, the validity check, and the trim along the glideslope.
#include <optional>
#include <string>

#include "landsim/airframe/dynamics.hpp"
#include "landsim/airframe/trim.hpp"
#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/sim/scenario.hpp"

namespace landsim::sim {

// The airframe at state x with controls u in the air data of its step (the atmosphere's wind and density).
airframe::Evaluation<double> evaluation(const Scenario& s, const Vehicle& v, const State& x, const Controls& u,
                                        const atmosphere::AirData& air);

// The controls trimmed on the 3° glideslope at the pilot's approach speed and a height (δB_trim(θ = −3°) of
// docs/specification.md §9).
airframe::TrimResult glideslope_trim(const Scenario& s, const Vehicle& v, double airspeed, double height);

// The derived quantities published with a state (docs/architecture.md "Processes and data flow" step 1) and recorded.
struct Derived {
  double alpha = 0, beta = 0, airspeed = 0, normal_load_factor = 0, gear_height = 0, climb_rate = 0;
  // The deviations in DDM from the landing's ILS as received at the centre of mass (nav::ils_deviation,
  // docs/specification.md §3; issue 16: the report's), positive right and above; NaN on a deck landing (its ILS moves
  // with the deck).
  double localizer_ddm = 0, glideslope_ddm = 0;
};
Derived derive(const Scenario& s, const Vehicle& v, const State& x, const Controls& u, const atmosphere::AirData& air);
// The same from the airframe's evaluation e at state x, made once for the record and the validity check.
Derived derived(const Scenario& s, const Vehicle& v, const State& x, const airframe::Evaluation<double>& e);

// Whether the state may go on (validity range, finite): the message names vehicle, time and what is wrong.
std::optional<std::string> divergence(const Scenario& s, const Vehicle& v, double t, long step, const State& x,
                                      const airframe::Evaluation<double>& e);

}  // namespace landsim::sim
