#include "landsim/sim/takeover_study.hpp"

#include <algorithm>
#include <cmath>

#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/desired_trajectory.hpp"

namespace landsim::sim {
namespace {

struct History {
  std::vector<Sample> samples;  // one per step, in order
  VehicleResult result;
};

History fly(const Scenario& s, const Vehicle& v) {
  Scenario one = s;
  one.vehicles = {v};
  one.output_every = 1;
  History h;
  h.result = run_in_process(one, [&](const Sample& x) { h.samples.push_back(x); }, desired_trajectory_solver(one),
                            regulator_solver(one))
                 .vehicles.front();
  return h;
}

}  // namespace

std::vector<TakeoverPoint> standard_takeover_points(double pilot_flare_height) {
  const auto at_height = [](double h) { Takeover t; t.gear_height = h; return t; };
  Takeover capture, flare;
  capture.mode = control::AutolandMode::kGlideslopeTrack;
  flare.mode = control::AutolandMode::kFlare;
  return {{"glideslope capture", capture},
          {"glideslope capture, §11 regulator", capture, true},
          {"glideslope 150 m", at_height(150)},
          {"glideslope 60 m", at_height(60)},
          {"pilot's flare height", at_height(pilot_flare_height)},
          {"autoland's flare start", flare},
          {"flare 10 m", at_height(10)},
          {"flare 5 m", at_height(5)}};
}

std::vector<TakeoverOutcome> takeover_study(const Scenario& s, const std::vector<TakeoverPoint>& points,
                                            double window) {
  std::vector<TakeoverOutcome> out;
  const long window_steps = std::lround(window / s.frame);
  for (Vehicle v : s.vehicles) {
    if (!v.pilot || !v.autoland) continue;
    if (v.anthropocentric && !v.lands_on_deck()) v.pilot_capture = anthropocentric_capture(s, v).path;  // once for all
    Vehicle automatic = v;
    automatic.takeover.reset();
    const History reference = fly(s, automatic);
    for (const TakeoverPoint& p : points) {
      Vehicle taken = v;
      taken.takeover = p.when;
      taken.pilot->capture_regulator = p.regulator;
      const History h = fly(s, taken);
      TakeoverOutcome o;
      o.variant = v.name;
      o.point = p.name;
      o.end = h.result.reason;
      if (o.end == EndReason::kTouchdown) o.touchdown = evaluate_touchdown(h.result.landing, s.tolerances);
      const auto first = std::find_if(h.samples.begin(), h.samples.end(), [](const Sample& x) { return x.pilot_engaged; });
      if (first != h.samples.end()) {
        o.took_over = true;
        o.time = first->t;
        o.gear_height = first->gear_height;
        const std::size_t k0 = first - h.samples.begin();
        const std::size_t end = std::min({h.samples.size(), reference.samples.size(), k0 + window_steps + 1});
        for (std::size_t k = k0; k < end; ++k) {
          o.max_elevator_difference = std::max(
              o.max_elevator_difference, std::abs(h.samples[k].u[kElevator] - reference.samples[k].u[kElevator]));
          o.max_height_difference =
              std::max(o.max_height_difference, std::abs(h.samples[k].x[kYg] - reference.samples[k].x[kYg]));
        }
      }
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace landsim::sim
