#include "landsim/sim/desired_trajectory.hpp"

#include <stdexcept>

#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/flare_trial.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

PilotFlare anthropocentric_flare(const Scenario& s, const Vehicle& v) {
  if (!v.pilot) throw std::invalid_argument(v.name + ": the anthropocentric trajectory needs the vehicle's 'pilot'");
  // The pilot's nominal landing: vehicle v trimmed on the glideslope at his approach speed in the nominal air — still
  // air on a runway; on the deck, in the deck's axes (inertial), the still air moving over it (deck_landing.hpp).
  Scenario nominal = s;
  nominal.atmosphere = {};
  nominal.atmosphere.density_model = s.atmosphere.density_model;
  atmosphere::MeanWind over_deck;
  over_deck.at_reference = nominal_air(s, v).wind;
  nominal.atmosphere.wind = atmosphere::WindField(over_deck, std::nullopt, {});
  nominal.ship.reset();
  Vehicle pilot_only = v;  // keeps the nominal wind: his trims are the deck's
  pilot_only.ship_approach.reset();
  const auto trim = glideslope_trim(s, v, v.pilot->approach_speed, 100.0);
  pilot_only.initial_state = trim.x;
  pilot_only.initial_controls = trim.u;
  nominal.vehicles = {pilot_only};
  FlareTrialSetup setup{nominal, s.tolerances};
  const auto& law = v.pilot->flare_law;
  const pilot::FlareTrial t = fly_flare_trial(setup, law.height, law.thrust, v.pilot->flare.gain);
  if (!t.touched_down)
    throw std::runtime_error(v.name + ": the pilot's own flare from " + std::to_string(law.height) +
                             " m does not end in a touchdown");
  PilotFlare f;
  f.law = law;
  f.law.touchdown_sink_rate = t.sink_rate;
  f.touchdown_sink = t.sink_rate;
  f.touchdown_past_threshold = t.past_threshold;
  return f;
}

}  // namespace landsim::sim
