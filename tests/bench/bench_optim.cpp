// docs/specification.md §11: the capture from [A] Table 1 point H1 (docs/optimization.md's convergence figures). One
// gradient (CVODES forward + adjoint) per control-grid size, and whole solutions with [A]'s fixed metric and the
// quasi-Newton metric, with the seed's weights (k3 → |k3|), tf = 30 s — and with tf free from 30 s (issue 17).
// Counters: iterations, J, ‖Ψ‖ (scaled), first-order residual relative to the start, εr and εk at tf (degrees), tf.
// And docs/specification.md §12 (BM_IdentifyThenFlyFromH2, BM_PilotWeightsCramerRao).
#include <benchmark/benchmark.h>

#include "landsim/core/units.hpp"
#include "landsim/optim/gradient_method.hpp"
#include "landsim/optim/identifiability.hpp"
#include "landsim/optim/inverse.hpp"
#include "optim/h1_fixture.hpp"

using namespace landsim;
using namespace landsim::optim;

namespace {

CaptureProblem problem(int intervals) {
  CaptureProblem p = optim_test::h1_problem(30.0, intervals);
  p.criterion.k = CriterionWeights::seed_with_load_penalty();
  return p;
}

void BM_CaptureGradient(benchmark::State& state) {
  const CaptureProblem p = problem(static_cast<int>(state.range(0)));
  const Eigen::VectorXd theta = p.grid.constant(p.criterion.trim);
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_capture(p, theta, true));
  state.counters["parameters"] = p.grid.parameters();
}
BENCHMARK(BM_CaptureGradient)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

void BM_CaptureH1(benchmark::State& state) {
  CaptureProblem p = problem(static_cast<int>(state.range(1)));
  p.bounds.free_terminal_time = state.range(2) == 1;
  p.bounds.tf_min = 10.0;
  p.bounds.tf_max = 60.0;
  GradientOptions o;
  o.metric_update = state.range(0) == 0 ? Metric::kFixed : Metric::kQuasiNewton;
  o.max_iterations = 300;
  GradientResult r;
  for (auto _ : state) r = minimize_capture(p, p.constant(p.criterion.trim), o);
  const nav::IlsDeviation d = nav::ils_deviation(r.evaluation.xf.segment<3>(kXg), p.criterion.ils);
  state.counters["iterations"] = static_cast<double>(r.history.size() - 1);
  state.counters["forward_passes"] = r.evaluations;
  state.counters["converged"] = r.status == GradientStatus::kConverged;
  state.counters["J0"] = r.history.front().cost;
  state.counters["J"] = r.history.back().cost;
  state.counters["psi"] = r.history.back().psi_norm;
  state.counters["residual"] = r.history.back().stationarity / r.history.front().stationarity;
  state.counters["er_deg"] = d.glideslope / units::kDeg;
  state.counters["ek_deg"] = d.localizer / units::kDeg;
  state.counters["tf"] = p.grid_of(r.theta).tf;
}
// {metric: 0 fixed ([A]), 1 quasi-Newton} × {intervals} × {tf: 0 fixed at 30 s, 1 free from 30 s}
BENCHMARK(BM_CaptureH1)
    ->Args({1, 10, 0})
    ->Args({1, 20, 0})
    ->Args({0, 10, 0})
    ->Args({1, 10, 1})
    ->ArgNames({"quasi_newton", "intervals", "free_tf"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// docs/specification.md §12 with [A] Fig. 3's experiment: identify the synthetic pilot (§11 from H1, tight) from a
// 30–50 % wrong guess, then fly the identified and the true criterion from a second start H2 and compare. The seed
// prints no H2 state; ours is H1 mirrored about the runway's vertical plane (left of the localizer, heading right), 2
// km nearer and 262 m lower. Counters: the worst weight error, the largest position and control differences from H2.
void BM_IdentifyThenFlyFromH2(benchmark::State& state) {
  const optim_test::SolvedCapture pilot = optim_test::solve_h1_capture(true);
  const CriterionWeights truth = pilot.problem.criterion.k;
  State h2 = optim_test::h1();
  for (int i : {kVz, kWx, kWy, kPsi, kGamma, kZg}) h2[i] = -h2[i];
  h2[kXg] = -10000.0;
  h2[kYg] = 600.0;
  Identification id;
  std::vector<CaptureSample> flown, reference;
  for (auto _ : state) {
    id = identify_pilot_criterion(optim_test::record_of(pilot.problem, pilot.result.theta, 600),
                                  optim_test::wrong_guess(truth));
    for (const CriterionWeights* k : {&truth, static_cast<const CriterionWeights*>(&id.k)}) {
      CaptureProblem p = pilot.problem;
      p.x0 = h2;
      p.criterion.k = *k;
      GradientOptions o;
      o.metric_update = Metric::kQuasiNewton;
      o.max_iterations = 300;
      const GradientResult r = minimize_capture(p, p.grid.constant(p.criterion.trim), o);
      (k == &truth ? reference : flown) = simulate_capture(p, r.theta, 300);
    }
  }
  double dpos = 0, du = 0;
  for (size_t i = 0; i < flown.size(); ++i) {
    dpos = std::max(dpos, (flown[i].x.segment<3>(kXg) - reference[i].x.segment<3>(kXg)).norm());
    du = std::max(du, (flown[i].u - reference[i].u).cwiseAbs().maxCoeff());
  }
  const nav::IlsDeviation d = nav::ils_deviation(reference.back().x.segment<3>(kXg), pilot.problem.criterion.ils);
  state.counters["k_error_max"] = (id.k.vector().cwiseQuotient(truth.vector()).array() - 1.0).abs().maxCoeff();
  state.counters["identify_evaluations"] = id.search.evaluations;
  state.counters["h2_position_diff_m"] = dpos;
  state.counters["h2_control_diff"] = du;
  state.counters["h2_er_deg"] = d.glideslope / units::kDeg;
  state.counters["h2_ek_deg"] = d.localizer / units::kDeg;
}
BENCHMARK(BM_IdentifyThenFlyFromH2)->Iterations(1)->Unit(benchmark::kSecond);

// docs/specification.md §12, what one record can identify at all: the Cramér–Rao bound on the synthetic pilot's weights
// (H1, tight, 601 samples) at sensor grade, k5 fixed (identifiability.hpp). Counters: the bound on σ(ln k_i) with the
// start unknown and known, and the sensor-grade multiple at which the worst weight's bound reaches 5 %. ≈ 4 min.
void BM_PilotWeightsCramerRao(benchmark::State& state) {
  const optim_test::SolvedCapture pilot = optim_test::solve_h1_capture(true);
  const SensorNoise grade = optim_test::sensor_grade();
  WeightBound b;
  for (auto _ : state) b = cramer_rao_bound(pilot.problem, pilot.result.theta, pilot.options, grade, 600);
  static const char* const kNames[7][2] = {{"k1", "k1_start_known"}, {"k2", "k2_start_known"},
                                            {"k3", "k3_start_known"}, {"k4", "k4_start_known"},
                                            {"k5", "k5_start_known"}, {"k6", "k6_start_known"},
                                            {"k7", "k7_start_known"}};
  for (int i = 0; i < 7; ++i) {
    if (i == 4) continue;  // the normalisation
    state.counters[kNames[i][0]] = b.relative_std[i];
    state.counters[kNames[i][1]] = b.relative_std_start_known[i];
  }
  state.counters["grade_for_5pct"] = 0.05 / b.relative_std.maxCoeff();
  state.counters["solves"] = b.solves;
}
BENCHMARK(BM_PilotWeightsCramerRao)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
