#include "landsim/sim/flare_trial.hpp"

#include <cmath>
#include <stdexcept>

#include "landsim/airframe/touchdown.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/runner.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

namespace landsim::sim {

TouchdownTolerances flare_zone_tolerances() {
  TouchdownTolerances t;
  t.max_sink = 1.83;
  return t;
}

FlareTrialSetup nominal_landing(const Scenario& s, const Vehicle& v, const TouchdownTolerances& tolerances) {
  Scenario nominal = s;
  nominal.atmosphere = {};
  nominal.atmosphere.density_model = s.atmosphere.density_model;
  atmosphere::MeanWind air;
  air.at_reference = nominal_air(s, v).wind;
  nominal.atmosphere.wind = atmosphere::WindField(air, std::nullopt, {});
  nominal.ship.reset();
  Vehicle pilot_only = v;  // keeps the nominal wind: his trims are those of his landing
  pilot_only.ship_approach.reset();
  if (!v.pilot) throw std::invalid_argument(v.name + ": the nominal landing is the pilot's: give a 'pilot'");
  const auto trim = glideslope_trim(s, v, v.pilot->approach_speed, 100.0);
  pilot_only.initial_state = trim.x;
  pilot_only.initial_controls = trim.u;
  pilot_only.trim.reset();  // a given state from here
  nominal.vehicles = {pilot_only};
  return {nominal, tolerances};
}

pilot::FlareTrial fly_flare_trial(const FlareTrialSetup& setup, double flare_height, control::FlareThrust law,
                                  double k_y, const SampleSink& on_sample) {
  Scenario s = setup.scenario;
  s.vehicles.resize(1);
  Vehicle& v = s.vehicles.front();
  if (!v.pilot) throw std::invalid_argument("the flare-zone scenario's vehicle needs a 'pilot'");
  v.autoland.reset();
  v.autopilot.reset();
  v.takeover.reset();
  v.ship_approach.reset();
  v.pilot->flare_law.height = flare_height;
  v.pilot->flare_law.thrust = law;
  v.pilot->flare.gain = k_y;
  // The trimmed state moved along its glideslope to `lead` above the flare height (gear height).
  const double gear_below_cg = v.initial_state[kYg] - airframe::main_gear_height(v.initial_state, s.aircraft);
  const double height = flare_height + setup.lead + gear_below_cg;
  const nav::IlsGeometry& ils = v.pilot->ils;
  v.initial_state[kYg] = height;
  v.initial_state[kXg] = ils.glideslope_x - height / std::tan(nav::received_glideslope_angle(ils));  // on his beam
  v.initial_state[kZg] = 0.0;
  s.end_time = 120.0;
  s.stop_at_touchdown = true;
  const VehicleResult r = run_in_process(s, [&](const Sample& x) { if (on_sample) on_sample(x); }).vehicles.front();
  pilot::FlareTrial trial;
  trial.sink_rate = -r.last.climb_rate;
  trial.past_threshold = r.last.x[kXg] - setup.tolerances.threshold_x;
  trial.airspeed = r.last.airspeed;
  trial.touched_down = r.reason == EndReason::kTouchdown;
  if (!trial.touched_down) return trial;  // stalled, diverged or floated away: outside
  const TouchdownReport t = evaluate_touchdown(r.last, setup.tolerances);
  // A float that ends long is "too long" even if it then drops hard: the distance is the first thing lost.
  if (t.past_threshold > setup.tolerances.max_past_threshold) trial.outcome = pilot::FlareOutcome::kTooLong;
  else if (t.sink_rate > setup.tolerances.max_sink) trial.outcome = pilot::FlareOutcome::kTooHard;
  else if (t.past_threshold < setup.tolerances.min_past_threshold) trial.outcome = pilot::FlareOutcome::kTooShort;
  else if (t.airspeed < v.pilot->approach_speed - setup.max_speed_loss) trial.outcome = pilot::FlareOutcome::kTooSlow;
  else if (!t.within_tolerances()) trial.outcome = pilot::FlareOutcome::kOther;
  else trial.outcome = pilot::FlareOutcome::kWithin;
  return trial;
}

pilot::FlareTrialFunction flare_trials(const FlareTrialSetup& setup) {
  return [&setup](double h, control::FlareThrust law, double k_y) { return fly_flare_trial(setup, h, law, k_y); };
}

}  // namespace landsim::sim
