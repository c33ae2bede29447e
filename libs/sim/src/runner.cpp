#include "landsim/sim/runner.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "landsim/airframe/plant.hpp"
#include "landsim/airframe/touchdown.hpp"
#include "landsim/sim/arbiter.hpp"
#include "landsim/sim/automatic_controls.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/pilot_controls.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"
#include "landsim/sim/vehicle_recording.hpp"
#include "landsim/sim/vehicle_frame.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

namespace {

// One vehicle's lockstep loop body, frame by frame: the roles' step functions in the order of the distributed
// frame — the plant's arbitration and state k, the atmosphere's air and the ship at k, the autopilot's and the
// pilot's controls of k, the plant's frame k (docs/architecture.md "Processes and data flow").
struct VehicleRun {
  const Scenario& s;
  const Vehicle& v;
  airframe::Plant plant;
  Arbiter arbiter;
  AutomaticControls automatic;
  std::optional<PilotControls> pilot;
  State x;
  Controls flown;  // over the frame before
  std::optional<control::AutolandMode> mode;  // the autoland's, after the step before
  bool done = false;
  VehicleRecording recording;
  VehicleResult result;

  VehicleRun(const Scenario& scenario, const Vehicle& vehicle, const DesiredTrajectorySolver& desired,
             const RegulatorSolver& regulator, const SampleSink& sink)
      : s(scenario), v(vehicle),
        plant(s.aircraft, s.config(v), s.model, s.frame, s.atmosphere.density_model, s.stop_at_touchdown),
        arbiter(v), automatic(s, v, desired), recording(s, v, sink) {
    if (v.pilot) pilot.emplace(s, v, regulator);
    const auto point = trim_point(v);
    const InitialCondition start = initial_condition(s, v, point ? s.atmosphere.at(*point, 0.0) : atmosphere::AirData{});
    x = start.x;
    flown = start.u;
  }

  void frame(long k) {
    const double t = static_cast<double>(k) * s.frame;
    const ControlRole engaged = arbiter.decide(t, airframe::main_gear_height(x, s.aircraft), mode);
    ControlInputs in{k, t, x, flown, s.atmosphere.at(Eigen::Vector3d(x[kXg], x[kYg], x[kZg]), t), std::nullopt, false};
    if (s.ship) in.ship = ship::ship_state(*s.ship, t);
    in.engaged = engaged == ControlRole::kAutopilot;
    Controls u = automatic.step(in);
    mode = automatic.mode();
    if (pilot) {
      in.engaged = engaged == ControlRole::kPilot;
      const Controls pilot_u = pilot->step(in);
      if (in.engaged) u = pilot_u;
    }
    const atmosphere::AirData& air = in.air;
    const auto sample = [&](long step, double time, const Derived& d) {
      Sample r = make_sample(v.id, step, time, x, u, air, d);
      r.pilot_engaged = engaged == ControlRole::kPilot;
      return r;
    };
    const airframe::Evaluation<double> at_k = evaluation(s, v, x, u, air);
    recording.frame(sample(k, t, derived(s, v, x, at_k)), in.ship);
    // An end before the integration keeps state k.
    const FrameOutcome out = fly_frame(s, v, plant, k, x, u, air, at_k, in.ship);
    flown = u;
    if (!out.end) return;
    if (*out.end == EndReason::kTouchdown)  // inside frame k
      recording.frame(sample(k + 1, out.t, derive(s, v, x, u, air)), in.ship);
    result = recording.finish(*out.end, out.message);
    done = true;
  }
};

}  // namespace

RunResult run_in_process(const Scenario& s, const SampleSink& sink, const DesiredTrajectorySolver& desired,
                         const RegulatorSolver& regulator) {
  std::vector<std::unique_ptr<VehicleRun>> runs;
  for (const auto& v : s.vehicles) runs.push_back(std::make_unique<VehicleRun>(s, v, desired, regulator, sink));
  for (long k = 0;; ++k) {
    bool all_done = true;
    for (auto& r : runs) {
      if (!r->done) r->frame(k);
      all_done = all_done && r->done;
    }
    if (all_done) break;
  }
  RunResult result;
  for (auto& r : runs) result.vehicles.push_back(r->result);
  return result;
}

}  // namespace landsim::sim
