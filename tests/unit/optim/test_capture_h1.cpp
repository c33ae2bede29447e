// docs/specification.md §11: the glideslope capture from [A] Table 1 point H1 with the seed's weights (k3 read as
// |k3|): J decreases, ‖Ψ‖ falls below the stated tolerance, the aircraft ends on the glideslope and the localizer.
// And the finding behind the |k3| reading: with the printed k3 < 0 the criterion is unbounded below.
// Issue 17: the same capture with a free terminal time (it ends where the fixed-time optimum is least), and with
// the ailerons bounded (held at the bound, the constraints still met).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>

#include "landsim/airframe/validity.hpp"
#include "landsim/core/units.hpp"
#include "landsim/optim/gradient_method.hpp"
#include "optim/h1_fixture.hpp"

using namespace landsim;
using namespace landsim::optim;

namespace {

void print(const GradientResult& r, double seconds) {
  const auto& h = r.history;
  std::cout << "  " << h.size() - 1 << " iterations, " << r.evaluations << " forward passes, " << seconds
            << " s: J " << h.front().cost << " → " << h.back().cost << ", ‖Ψ‖ " << h.front().psi_norm << " → "
            << h.back().psi_norm << ", stationarity " << h.front().stationarity << " → " << h.back().stationarity
            << ", status " << static_cast<int>(r.status) << "\n";
}

GradientResult timed(const CaptureProblem& p, const GradientOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  GradientResult r = minimize_capture(p, p.constant(p.criterion.trim), o);
  print(r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return r;
}

// Every iterate that meets the constraints has a J no higher than the previous such iterate.
void expect_cost_falls(const GradientResult& r, const GradientOptions& o) {
  double last = std::numeric_limits<double>::infinity();
  for (const auto& it : r.history) {
    if (it.psi_norm > o.psi_tolerance) continue;
    EXPECT_LE(it.cost, last + 1e-9 * std::abs(last)) << "iteration " << it.iteration;
    last = it.cost;
  }
  EXPECT_LT(r.history.back().cost, 0.2 * r.history.front().cost);
}

TEST(CaptureH1, QuasiNewtonMetricReachesTheGlideslopeWithinTheTolerance) {
  const optim_test::SolvedCapture pilot = optim_test::solve_h1_capture(false);
  const CaptureProblem& p = pilot.problem;
  const GradientOptions& o = pilot.options;
  const GradientResult& r = pilot.result;
  print(r, pilot.seconds);
  EXPECT_EQ(r.status, GradientStatus::kConverged);
  EXPECT_LE(r.history.back().psi_norm, o.psi_tolerance);
  EXPECT_LT(r.history.back().projected_gradient, 1e-4 * r.history.front().projected_gradient);
  expect_cost_falls(r, o);

  // On the glideslope and the localizer at tf (the trim controls alone end 1.45° above, 3.5° right).
  const nav::IlsDeviation d = nav::ils_deviation(r.evaluation.xf.segment<3>(kXg), p.criterion.ils);
  std::cout << "  at tf: εr " << d.glideslope / units::kDeg << "°, εk " << d.localizer / units::kDeg << "°, ν "
            << r.nu.transpose() << "\n";
  EXPECT_LT(std::abs(d.glideslope), 0.15 * units::kDeg);
  EXPECT_LT(std::abs(d.localizer), 0.15 * units::kDeg);
  // Within the model's validity range all the way, throttle inside 0…1.
  for (const auto& s : simulate_capture(p, r.theta, 60)) {
    const auto e = airframe::evaluate(s.x, s.u, p.environment, *p.aircraft, *p.configuration);
    EXPECT_FALSE(airframe::validity_violation(s.x, e, p.aircraft->validity)) << "t = " << s.t;
    EXPECT_GT(s.u[kThrottle], 0.0);
    EXPECT_LT(s.u[kThrottle], 1.0);
  }
}

TEST(CaptureH1, FixedMetricGradientMethodLowersJAndMeetsTheConstraints) {
  // [A]'s method as printed (W fixed, steepest descent): slow, but J falls and Ψ → 0.
  CaptureProblem p = optim_test::h1_problem(30.0, 6);
  p.criterion.k = CriterionWeights::seed_with_load_penalty();
  GradientOptions o;
  o.max_iterations = 25;
  const GradientResult r = timed(p, o);
  EXPECT_LE(r.history.back().psi_norm, o.psi_tolerance);
  expect_cost_falls(r, o);
}

TEST(CaptureH1, ThePrintedNegativeK3MakesTheCriterionUnboundedBelow) {
  // With k3 = −5.72e-2 pitching harder always pays: J falls without bound while the aircraft leaves the
  // model's validity range (docs/optimization.md) — the reason for the |k3| reading.
  CaptureProblem p = optim_test::h1_problem(30.0, 6);
  ASSERT_LT(p.criterion.k.k3, 0.0);
  GradientOptions o;
  o.max_iterations = 8;
  const GradientResult r = timed(p, o);
  EXPECT_LT(r.history.back().cost, -50.0);
  EXPECT_LT(r.history.back().cost, 20 * r.history.front().cost);
  bool left = false;
  for (const auto& s : simulate_capture(p, r.theta, 60)) {
    const auto e = airframe::evaluate(s.x, s.u, p.environment, *p.aircraft, *p.configuration);
    left = left || airframe::validity_violation(s.x, e, p.aircraft->validity).has_value();
  }
  EXPECT_TRUE(left);
}

// The seed's capture from H1 (k3 → |k3|, N = 10, quasi-Newton) for a terminal time tf.
CaptureProblem h1_capture(double tf) {
  CaptureProblem p = optim_test::h1_problem(tf, 10);
  p.criterion.k = CriterionWeights::seed_with_load_penalty();
  return p;
}

GradientOptions quasi_newton() {
  GradientOptions o;
  o.metric_update = Metric::kQuasiNewton;
  o.max_iterations = 300;
  return o;
}

TEST(CaptureH1, AFreeTerminalTimeEndsWhereTheFixedTimeOptimumIsLeast) {
  CaptureProblem p = h1_capture(30.0);  // tf starts at 30 s
  p.bounds.free_terminal_time = true;
  p.bounds.tf_min = 10.0;
  p.bounds.tf_max = 60.0;
  const GradientOptions o = quasi_newton();
  const GradientResult r = timed(p, o);
  const double tf = r.theta[r.theta.size() - 1];
  ASSERT_EQ(r.status, GradientStatus::kConverged);
  EXPECT_LE(r.history.back().psi_norm, o.psi_tolerance);
  // The fixed-time optimum J*(tf) at tf and 2 s either side: the free solution is (to the solver's accuracy) the
  // least of them, and far below the 30 s capture's.
  std::map<double, double> fixed;
  for (double t : {tf - 2.0, tf, tf + 2.0, 30.0}) fixed[t] = timed(h1_capture(t), o).evaluation.cost;
  const double j = r.evaluation.cost;
  std::cout << "  free tf " << tf << " s, J " << j << "; fixed J*(" << tf - 2 << ") " << fixed[tf - 2.0] << ", J*(" << tf
            << ") " << fixed[tf] << ", J*(" << tf + 2 << ") " << fixed[tf + 2.0] << ", J*(30) " << fixed[30.0] << "\n";
  EXPECT_GT(tf, 15.0);
  EXPECT_LT(tf, 25.0);
  EXPECT_LT(j, 0.7 * fixed[30.0]);
  EXPECT_LT(j, 1.03 * fixed[tf]);
  EXPECT_LT(j, 1.03 * fixed[tf - 2.0]);
  EXPECT_LT(j, 1.03 * fixed[tf + 2.0]);
}

TEST(CaptureH1, BoundedAileronsAreHeldAtTheBoundAndTheConstraintsStillMet) {
  const GradientOptions o = quasi_newton();
  const GradientResult free = timed(h1_capture(30.0), o);  // its ailerons reach 0.29 rad
  CaptureProblem p = h1_capture(30.0);
  p.bounds.lower[kAileron] = -0.2;
  p.bounds.upper[kAileron] = 0.2;
  const GradientResult r = timed(p, o);
  ASSERT_EQ(r.status, GradientStatus::kConverged);
  EXPECT_LE(r.history.back().psi_norm, o.psi_tolerance);
  double peak = 0;
  for (int k = 0; k < p.grid.nodes(); ++k) peak = std::max(peak, std::abs(r.theta[kControlSize * k + kAileron]));
  double free_peak = 0;
  for (int k = 0; k < p.grid.nodes(); ++k) free_peak = std::max(free_peak, std::abs(free.theta[kControlSize * k + kAileron]));
  std::cout << "  aileron peak " << free_peak << " rad free, " << peak << " rad bounded; J " << free.evaluation.cost
            << " → " << r.evaluation.cost << "\n";
  EXPECT_GT(free_peak, 0.25);
  EXPECT_DOUBLE_EQ(peak, 0.2);  // on the bound, not beyond it
  EXPECT_GT(r.evaluation.cost, free.evaluation.cost);
  EXPECT_LT(r.evaluation.cost, 1.1 * free.evaluation.cost);
  const nav::IlsDeviation d = nav::ils_deviation(r.evaluation.xf.segment<3>(kXg), p.criterion.ils);
  EXPECT_LT(std::abs(d.glideslope), 0.15 * units::kDeg);
  EXPECT_LT(std::abs(d.localizer), 0.15 * units::kDeg);
}

}  // namespace
