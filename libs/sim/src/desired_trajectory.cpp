#include "landsim/sim/desired_trajectory.hpp"

#include <stdexcept>

#include "landsim/sim/flare_trial.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

PilotFlare anthropocentric_flare(const Scenario& s, const Vehicle& v) {
  if (!v.pilot) throw std::invalid_argument(v.name + ": the anthropocentric trajectory needs the vehicle's 'pilot'");
  const FlareTrialSetup setup = nominal_landing(s, v, s.tolerances);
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
