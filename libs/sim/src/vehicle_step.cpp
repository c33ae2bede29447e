#include "landsim/sim/vehicle_step.hpp"

#include <sstream>

#include "landsim/core/units.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/desired_trajectory.hpp"

#include "landsim/airframe/air_relative.hpp"
#include "landsim/airframe/touchdown.hpp"
#include "landsim/airframe/validity.hpp"

namespace landsim::sim {
namespace {

airframe::Evaluation<double> evaluation(const Scenario& s, const Vehicle& v, const State& x, const Controls& u,
                                        const atmosphere::AirData& air) {
  airframe::Environment env;
  env.wind = air.wind;
  env.density = s.atmosphere.density_model;
  return airframe::evaluate<double>(x, u, env, s.aircraft, s.config(v), s.model);
}

// The air the initial state was trimmed in (its wind at t = 0), still air for a given state: the loops are designed,
// and their load-factor reference taken, where the aircraft is in level flight.
airframe::Environment trim_environment(const Scenario& s, const Vehicle& v) {
  if (v.trim) return v.trim->environment;
  airframe::Environment env;
  env.density = s.atmosphere.density_model;
  return env;
}

// The deck landing's hand-over from the ship approach waits for the wings to be level (docs/ship-landing.md).
constexpr double kHandoverBank = 2.0 * units::kDeg, kHandoverRollRate = 0.5 * units::kDeg;

}  // namespace

ControlSource::ControlSource(const Scenario& s, const Vehicle& v) : scenario_(s), vehicle_(v), last_(v.initial_controls) {
  if (v.autopilot)
    holds_.emplace(*v.autopilot, control::HoldGains{}, control::Authority{}, v.initial_controls, s.frame);
  const airframe::Environment env = trim_environment(s, v);
  // The loops designed from the aircraft's own linearization at the initial (trimmed) state.
  const std::optional<control::AutopilotDesign> design =
      v.ship_approach || v.autoland
          ? std::optional(control::design_autopilot(
                airframe::jacobians(v.initial_state, v.initial_controls, env, s.aircraft, s.config(v), s.model),
                v.initial_state))
          : std::nullopt;
  if (v.ship_approach) {  // SPEC §14: the roll channel of the autoland's design
    bank_flight_.emplace(design->roll, v.initial_controls,
                         v.ship_approach->altitude, v.ship_approach->airspeed, s.frame);
    control::ShipLineGuidanceParams p;
    p.bank_limit = v.ship_approach->bank_limit;
    p.along_limit = v.ship_approach->along_limit;
    ship_line_.emplace(p);
  }
  if (v.autoland) {
    const double ny = airframe::evaluate<double>(v.initial_state, v.initial_controls, env, s.aircraft, s.config(v),
                                                 s.model).normal_load_factor;
    control::AutolandSettings settings = *v.autoland;
    if (v.anthropocentric) {  // SPEC §13: the pilot's flare, and on a runway his glideslope capture
      settings.flare = anthropocentric_flare(s, v).law;
      if (!v.lands_on_deck()) settings.capture = v.pilot_capture ? *v.pilot_capture : anthropocentric_capture(s, v).path;
    }
    settings.on_localizer = v.lands_on_deck();
    autoland_plan_.emplace(AutolandPlan{*design, settings, ny});
    if (!v.lands_on_deck()) autoland_.emplace(autoland_plan_->design, settings, v.initial_controls, ny, s.frame);
  }
  if (v.pilot) {
    pilot::GlideslopeTrim elevator;
    for (double h : {0.0, 150.0, 300.0, 600.0, 1200.0})
      elevator.emplace_back(h, glideslope_trim(s, v, v.pilot->approach_speed, h).u[kElevator]);
    pilot_.emplace(*v.pilot, glideslope_trim(s, v, v.pilot->approach_speed, 150.0).u, elevator, s.frame);
    pilot_engaged_ = !v.autoland && !v.autopilot;  // nothing else flies it
    if (pilot_engaged_) takeover_time_ = 0.0;
  }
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

std::vector<control::ModeChange> ControlSource::take_mode_changes() {
  return autoland_ ? autoland_->take_mode_changes() : std::vector<control::ModeChange>{};
}

Controls ControlSource::step(double t, const State& x, const atmosphere::AirData& air) {
  Controls u = vehicle_.initial_controls;
  std::optional<control::AutolandMeasurement> measured;  // in the landing's axes: the runway's or the deck's
  if (autoland_plan_ || pilot_ || ship_line_) {
    const auto e = evaluation(scenario_, vehicle_, x, last_, air);
    measured = control::AutolandMeasurement{t, x, e.xdot.segment<3>(kXg), e.airspeed, e.alpha_fuselage, e.beta,
                                            e.normal_load_factor, airframe::main_gear_height(x, scenario_.aircraft)};
  }
  bool handover = false;
  if (ship_line_ && !autoland_) {  // SPEC §14: onto the moving line
    const Eigen::Vector3d& velocity = measured->ground_velocity;
    const control::HorizontalMotion motion{{x[kXg], x[kZg]}, {velocity.x(), velocity.z()}};
    const double bank = ship_line_->bank_command(t, motion, ship::ship_state(*scenario_.ship, t), {air.wind.x(), air.wind.z()});
    handover = autoland_plan_ && ship_line_->mode() == control::ShipLineMode::kTracking &&
               std::abs(x[kGamma]) < kHandoverBank && std::abs(x[kWx]) < kHandoverRollRate;
    if (handover) {
      // On the line, wings level: the autoland lands on the deck from here, bumpless. Its bank law is the ship
      // guidance's tracking law (lateral_guidance's line_capture_bank) and it goes on with the roll channel flown;
      // its pitch loop and autothrottle start from the trim they were designed at, aligned to the controls flown.
      autoland_.emplace(autoland_plan_->design, autoland_plan_->settings, vehicle_.initial_controls,
                        autoland_plan_->ny_trim, scenario_.frame);
      autoland_->continue_roll(bank_flight_->roll_channel());
    } else {
      u = bank_flight_->controls({x, measured->airspeed, measured->alpha, velocity.y()}, measured->beta, bank);
    }
  }
  if (measured && vehicle_.lands_on_deck()) measured = in_deck_axes(*measured, ship::ship_state(*scenario_.ship, t));
  if (autoland_) u = autoland_->step(*measured);
  if (handover) autoland_->align(last_, u);
  if (holds_) {
    const auto a = airframe::air_relative<double>(x, air.wind);
    control::Measurement m;
    m.x = x;
    m.airspeed = a.airspeed;
    m.alpha = a.alpha_fuselage;
    m.climb_rate = a.body_to_earth.row(1).dot(x.head<3>());
    u = holds_->step(m);
  }
  automatic_ = u + vehicle_.script.at(t);
  last_ = automatic_;
  if (pilot_) {
    pilot_u_ = pilot_->step(*measured);
    const auto mode = autoland_ ? std::optional(autoland_->mode()) : std::nullopt;
    // Due only while there is an automatic flight to take over from: on a deck landing, from the hand-over on.
    if (!pilot_engaged_ && (autoland_ || holds_) && vehicle_.takeover &&
        vehicle_.takeover->due(t, measured->gear_height, mode)) {
      pilot_engaged_ = true;
      takeover_time_ = t;
      pilot_u_ = pilot_->take_over(automatic_);
    }
    if (pilot_engaged_) last_ = *pilot_u_;
  }
  return last_;
}

Derived derive(const Scenario& s, const Vehicle& v, const State& x, const Controls& u, const atmosphere::AirData& air) {
  const auto e = evaluation(s, v, x, u, air);
  return {e.alpha, e.beta, e.airspeed, e.normal_load_factor, airframe::main_gear_height(x, s.aircraft), e.xdot[kYg]};
}

std::optional<std::string> divergence(const Scenario& s, const Vehicle& v, double t, long step, const State& x,
                                      const Controls& u, const atmosphere::AirData& air) {
  const auto bad = airframe::validity_violation(x, evaluation(s, v, x, u, air), s.aircraft.validity);
  if (!bad) return std::nullopt;
  std::ostringstream m;
  m << v.name << " diverged at t = " << t << " s (step " << step << "): " << *bad;
  return m.str();
}

}  // namespace landsim::sim
