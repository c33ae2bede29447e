// One vehicle, 150 s at a 100 Hz frame, in one process (issue: flight physics core). The headline figure is
// the counter real_time_factor = simulated seconds per wall second (goal: ≥ 2000). The pieces of a frame are
// measured alongside, in the same run, so they can be read as ratios.
#include <benchmark/benchmark.h>

#include "landsim/airframe/jacobian.hpp"
#include "landsim/airframe/plant.hpp"
#include "landsim/airframe/trim.hpp"
#include "landsim/core/units.hpp"
#include "landsim/sim/runner.hpp"

using namespace landsim;

namespace {

// The default scenario's trim point, flown level.
airframe::TrimRequest level_trim(const sim::Scenario& x) {
  airframe::TrimRequest req = *x.vehicles.front().trim;
  req.flight_path = 0;
  return req;
}

// The default scenario flown level at 300 m for 150 s, in moderate Dryden turbulence with a crosswind.
const sim::Scenario& scenario() {
  static const sim::Scenario s = [] {
    sim::Scenario x = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/default.yaml");
    atmosphere::MeanWind mean;
    mean.at_reference = {-5, 0, 3};
    x.atmosphere.wind = atmosphere::WindField(mean, atmosphere::DrydenField(11, 30 * units::kKnot), {});
    sim::Vehicle& v = x.vehicles.front();
    airframe::TrimRequest req = level_trim(x);
    req.environment.wind = x.atmosphere.wind.at({req.x, req.height, req.z}, 0.0);
    const auto t = airframe::trim(x.aircraft, x.config(v), req);
    v.initial_state = t.x;
    v.initial_controls = t.u;
    v.trim.reset();  // a given state (a trim request would be flown in the scenario's air)
    x.end_time = 150.0;
    x.frame = 0.01;
    x.stop_at_touchdown = false;
    return x;
  }();
  return s;
}

void BM_Run150s(benchmark::State& state) {
  const auto& s = scenario();
  int steps = 0;
  for (auto _ : state) {
    const auto r = sim::run_in_process(s, [](const sim::Sample& x) { benchmark::DoNotOptimize(x.x[0]); });
    steps = static_cast<int>(r.vehicles.front().steps);
    if (r.diverged()) state.SkipWithError(r.vehicles.front().message.c_str());
  }
  state.counters["frames"] = steps;
  state.counters["real_time_factor"] = benchmark::Counter(s.end_time, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Run150s)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The same flight in still air: the plant alone, without the turbulence field's 512 Fourier modes a frame.
void BM_Run150sStillAir(benchmark::State& state) {
  sim::Scenario s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/default.yaml");
  s.end_time = scenario().end_time;
  s.frame = scenario().frame;
  s.stop_at_touchdown = false;
  s.atmosphere.wind = {};
  sim::Vehicle& v = s.vehicles.front();
  airframe::TrimRequest req = level_trim(s);
  req.environment = {};
  const auto t = airframe::trim(s.aircraft, s.config(v), req);
  v.initial_state = t.x;
  v.initial_controls = t.u;
  v.trim.reset();  // a given state (a trim request would be flown in the scenario's air)
  for (auto _ : state) {
    const auto r = sim::run_in_process(s, [](const sim::Sample& x) { benchmark::DoNotOptimize(x.x[0]); });
    if (r.diverged()) state.SkipWithError(r.vehicles.front().message.c_str());
  }
  state.counters["real_time_factor"] = benchmark::Counter(s.end_time, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Run150sStillAir)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_PlantStep(benchmark::State& state) {
  const auto& s = scenario();
  const sim::Vehicle& v = s.vehicles.front();
  airframe::Plant plant(s.aircraft, s.config(v), s.model, s.frame, s.atmosphere.density_model, false);
  const Eigen::Vector3d wind(-5, 0, 3);
  for (auto _ : state) {
    auto next = plant.step(v.initial_state, v.initial_controls, wind, 0.0);
    benchmark::DoNotOptimize(next.x);
  }
}
BENCHMARK(BM_PlantStep);

void BM_WindAtVehicle(benchmark::State& state) {
  const auto& s = scenario();
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.atmosphere.at({-5000 + 80 * t, 300, 0}, t));
    t += 0.01;
  }
}
BENCHMARK(BM_WindAtVehicle);

void BM_Derivative(benchmark::State& state) {
  const auto& s = scenario();
  airframe::Environment env;
  for (auto _ : state)
    benchmark::DoNotOptimize(airframe::derivative<double>(s.vehicles[0].initial_state, s.vehicles[0].initial_controls,
                                                          env, s.aircraft, s.config(s.vehicles[0]), s.model));
}
BENCHMARK(BM_Derivative);

void BM_ExactJacobians(benchmark::State& state) {
  const auto& s = scenario();
  airframe::Environment env;
  for (auto _ : state)
    benchmark::DoNotOptimize(airframe::jacobians(s.vehicles[0].initial_state, s.vehicles[0].initial_controls, env,
                                                 s.aircraft, s.config(s.vehicles[0])));
}
BENCHMARK(BM_ExactJacobians);

void BM_Trim(benchmark::State& state) {
  const auto& s = scenario();
  for (auto _ : state)
    benchmark::DoNotOptimize(airframe::trim(s.aircraft, s.config(s.vehicles[0]), *s.vehicles[0].trim));
}
BENCHMARK(BM_Trim)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
