#pragma once
// docs/specification.md §10: one flare flown by the modelled pilot on the nonlinear aircraft — on the glideslope from
// `lead` metres above the flare height, the flare from there with the law and K_y asked — judged against the zone's
// tolerances: the trial function the flare-zone search of libs/pilot calls (docs/pilot-landing.md).
#include "landsim/core/units.hpp"
#include "landsim/pilot/flare_zone.hpp"
#include "landsim/sim/runner.hpp"
#include "landsim/sim/scenario.hpp"
#include "landsim/sim/touchdown_tolerances.hpp"

namespace landsim::sim {

struct FlareTrialSetup {
  Scenario scenario;  // aircraft, atmosphere, frame; vehicle 1: its configuration, trimmed state and pilot
  TouchdownTolerances tolerances;
  double lead = 10.0;  // m of glideslope flown before the flare height
  // The touchdown's speed floor: at most this far below the pilot's approach speed (10 kt: Boeing's 747 warning of
  // a tail strike at 10–12° of pitch once 10–15 kt below Vref; docs/pilot-landing.md "The speed floor").
  double max_speed_loss = 10.0 * units::kKnot;
};

// The zone's tolerances: the touchdown distances of docs/specification.md §15 with a normal landing's sink rate, 1.83
// m/s (6 ft/s, 60 % of the structural limit; docs/pilot-landing.md).
TouchdownTolerances flare_zone_tolerances();

// The pilot's nominal landing, the flare trials' setup: vehicle v (its pilot, configuration, nominal wind) alone,
// trimmed on the glideslope at his approach speed (100 m) in the nominal air of its landing — still air on a runway;
// on the deck, in the deck's axes (inertial), the still air moving over it (deck_landing.hpp's nominal_air).
FlareTrialSetup nominal_landing(const Scenario& s, const Vehicle& v, const TouchdownTolerances& tolerances);

// Throws std::invalid_argument if vehicle 1 has no pilot. The frames the runner records go to
// on_sample, when given (every output_every-th: the scenario's).
pilot::FlareTrial fly_flare_trial(const FlareTrialSetup& setup, double flare_height, control::FlareThrust law,
                                  double k_y, const SampleSink& on_sample = {});
pilot::FlareTrialFunction flare_trials(const FlareTrialSetup& setup);

}  // namespace landsim::sim
