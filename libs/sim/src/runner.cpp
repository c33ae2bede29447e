#include "landsim/sim/runner.hpp"

#include <cmath>
#include <memory>

#include "landsim/airframe/plant.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

namespace landsim::sim {

Sample make_sample(int vehicle, long step, double t, const State& x, const Controls& u, const atmosphere::AirData& air,
                   const Derived& d) {
  return {vehicle, step, t, x, u, air, d.alpha, d.beta, d.airspeed, d.normal_load_factor, d.gear_height, d.climb_rate};
}

std::string_view end_reason_name(EndReason r) {
  switch (r) {
    case EndReason::kEndTime: return "end_time";
    case EndReason::kTouchdown: return "touchdown";
    case EndReason::kDiverged: return "diverged";
  }
  return "?";
}

bool RunResult::diverged() const {
  for (const auto& v : vehicles)
    if (v.reason == EndReason::kDiverged) return true;
  return false;
}

namespace {

// One vehicle's lockstep loop body, frame by frame.
struct VehicleRun {
  const Scenario& s;
  const Vehicle& v;
  airframe::Plant plant;
  ControlSource controls;
  State x;
  bool done = false;
  VehicleResult result;
  ApproachMonitor monitor;

  VehicleRun(const Scenario& scenario, const Vehicle& vehicle)
      : s(scenario), v(vehicle),
        plant(s.aircraft, s.config(v), s.model, s.frame, s.atmosphere.density_model, s.stop_at_touchdown),
        controls(s, v), x(v.initial_state) {
    result.vehicle = v.id;
  }

  void frame(long k, long last_step, const SampleSink& sink) {
    const double t = static_cast<double>(k) * s.frame;
    const atmosphere::AirData air = s.atmosphere.at(Eigen::Vector3d(x[kXg], x[kYg], x[kZg]), t);
    const Controls u = controls.step(t, x, air);
    result.last = make_sample(v.id, k, t, x, u, air, derive(s, v, x, u, air));
    result.last.pilot_engaged = controls.pilot_engaged();
    result.steps = k;
    if (auto bad = divergence(s, v, t, k, x, u, air)) {
      finish(EndReason::kDiverged, std::move(*bad), sink);
      return;
    }
    if (k >= last_step) {
      finish(EndReason::kEndTime, {}, sink);
      return;
    }
    if (k % s.output_every == 0) record(result.last, sink);
    const airframe::PlantStep next = plant.step(x, u, air.wind, t);
    x = next.x;
    if (next.touchdown) {
      result.last = make_sample(v.id, k + 1, next.t, x, u, air, derive(s, v, x, u, air));
      result.last.pilot_engaged = controls.pilot_engaged();
      result.steps = k + 1;
      finish(EndReason::kTouchdown, {}, sink);
    }
  }

  void record(const Sample& sample, const SampleSink& sink) {
    monitor.add(in_landing_axes(s, v, sample));
    sink(sample);
  }

  void finish(EndReason reason, std::string message, const SampleSink& sink) {
    result.reason = reason;
    result.message = std::move(message);
    record(result.last, sink);
    result.approach = monitor.summary();
    done = true;
  }
};

}  // namespace

RunResult run_in_process(const Scenario& s, const SampleSink& sink) {
  std::vector<std::unique_ptr<VehicleRun>> runs;
  for (const auto& v : s.vehicles) runs.push_back(std::make_unique<VehicleRun>(s, v));
  const long last_step = std::lround(s.end_time / s.frame);
  for (long k = 0;; ++k) {
    bool all_done = true;
    for (auto& r : runs) {
      if (!r->done) r->frame(k, last_step, sink);
      all_done = all_done && r->done;
    }
    if (all_done) break;
  }
  RunResult result;
  for (auto& r : runs) result.vehicles.push_back(r->result);
  return result;
}

}  // namespace landsim::sim
