#include "landsim/sim/vehicle_step.hpp"

#include <limits>
#include <sstream>

#include "landsim/core/units.hpp"
#include "landsim/nav/ils.hpp"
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
  return derived(s, v, x, evaluation(s, v, x, u, air));
}

Derived derived(const Scenario& s, const Vehicle& v, const State& x, const airframe::Evaluation<double>& e) {
  Derived d{e.alpha, e.beta, e.airspeed, e.normal_load_factor, airframe::main_gear_height(x, s.aircraft), e.xdot[kYg]};
  if (v.lands_on_deck()) {
    d.localizer_ddm = d.glideslope_ddm = std::numeric_limits<double>::quiet_NaN();
  } else {
    const nav::IlsDeviation ils = nav::ils_deviation(x.segment<3>(kXg), s.ils);
    d.localizer_ddm = ils.localizer_ddm;
    d.glideslope_ddm = ils.glideslope_ddm;
  }
  return d;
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
