#include "landsim/sim/vehicle_step.hpp"

#include <sstream>

#include "landsim/core/units.hpp"
#include "landsim/sim/deck_landing.hpp"

#include "landsim/airframe/touchdown.hpp"
#include "landsim/airframe/validity.hpp"

namespace landsim::sim {

airframe::Evaluation<double> evaluation(const Scenario& s, const Vehicle& v, const State& x, const Controls& u,
                                        const atmosphere::AirData& air) {
  airframe::Environment env;
  env.wind = air.wind;
  env.density = s.atmosphere.density_model;
  env.held_density = air.density;
  return airframe::evaluate<double>(x, u, env, s.aircraft, s.config(v), s.model);
}

airframe::TrimResult glideslope_trim(const Scenario& s, const Vehicle& v, double airspeed, double height) {
  airframe::TrimRequest req;
  req.airspeed = airspeed;
  req.flight_path = -3.0 * units::kDeg;
  req.height = height;
  req.environment = nominal_air(s, v);
  if (v.nominal_wind.squaredNorm() > 0) {  // the deck's glideslope: the path over the deck, on its line
    req.flight_path_over_ground = true;
    req.track = 0.0;
  }
  return airframe::trim(s.aircraft, s.config(v), req, s.model);
}

Derived derive(const Scenario& s, const Vehicle& v, const State& x, const Controls& u, const atmosphere::AirData& air) {
  return derived(s, x, evaluation(s, v, x, u, air));
}

Derived derived(const Scenario& s, const State& x, const airframe::Evaluation<double>& e) {
  return {e.alpha, e.beta, e.airspeed, e.normal_load_factor, airframe::main_gear_height(x, s.aircraft), e.xdot[kYg]};
}

std::optional<std::string> divergence(const Scenario& s, const Vehicle& v, double t, long step, const State& x,
                                      const airframe::Evaluation<double>& e) {
  const auto bad = airframe::validity_violation(x, e, s.aircraft.validity);
  if (!bad) return std::nullopt;
  std::ostringstream m;
  m << v.name << " diverged at t = " << t << " s (step " << step << "): " << *bad;
  return m.str();
}

}  // namespace landsim::sim
