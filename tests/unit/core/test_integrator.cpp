// FixedStepIntegrator (docs/specification.md §1): the classical RK4 step at a fixed step, by hand or by ARKode ERKStep.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "landsim/core/fixed_step_integrator.hpp"

using landsim::FixedStepIntegrator;

namespace {
FixedStepIntegrator::Rhs decay = [](double, std::span<const double> y, std::span<double> ydot) { ydot[0] = -y[0]; };

double integrate(double h, int steps) {
  FixedStepIntegrator integ(1, decay);
  std::vector<double> y{1.0};
  for (int k = 0; k < steps; ++k) integ.step(k * h, h, y);
  return y[0];
}
}  // namespace

TEST(FixedStepIntegrator, OneStepIsTheClassicalRungeKuttaFormula) {
  const double h = 0.1;
  // RK4 on ẏ = −y: y1 = 1 − h + h²/2 − h³/6 + h⁴/24 exactly.
  EXPECT_DOUBLE_EQ(integrate(h, 1), 1 - h + h * h / 2 - h * h * h / 6 + h * h * h * h / 24);
}

TEST(FixedStepIntegrator, ConvergesAtFourthOrder) {
  const double e1 = std::abs(integrate(0.1, 10) - std::exp(-1.0));
  const double e2 = std::abs(integrate(0.05, 20) - std::exp(-1.0));
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.1);
}

TEST(FixedStepIntegrator, IsBitReproducible) { EXPECT_EQ(integrate(0.01, 1000), integrate(0.01, 1000)); }

TEST(FixedStepIntegrator, LocatesAnEventInsideTheStep) {
  // ẏ = −1 from y = 0.95: the event y = 0 is at t = 0.95, inside the 10th step of 0.1 s.
  FixedStepIntegrator integ(
      1, [](double, std::span<const double>, std::span<double> ydot) { ydot[0] = -1.0; },
      [](double, std::span<const double> y) { return y[0]; });
  std::vector<double> y{0.95};
  FixedStepIntegrator::StepResult r{};
  int k = 0;
  for (; k < 20; ++k) {
    r = integ.step(k * 0.1, 0.1, y);
    if (r.event) break;
  }
  ASSERT_TRUE(r.event);
  EXPECT_EQ(k, 9);
  EXPECT_NEAR(r.t, 0.95, 1e-9);
  EXPECT_NEAR(y[0], 0.0, 1e-9);
}

TEST(FixedStepIntegrator, TheStepByHandIsARKodesStep) {
  // A nonlinear pendulum with a forcing in time, 500 steps: by hand (no event) and by ERKStep (an event function
  // never above zero sends every step to ARKode, which finds no crossing in it).
  const FixedStepIntegrator::Rhs pendulum = [](double t, std::span<const double> y, std::span<double> ydot) {
    ydot[0] = y[1];
    ydot[1] = -std::sin(y[0]) - 0.1 * y[1] + 0.3 * std::cos(2.0 * t);
  };
  FixedStepIntegrator by_hand(2, pendulum), by_arkode(2, pendulum, [](double, std::span<const double>) { return -1.0; });
  // The same scheme: what differs is the rounding of the sums' terms in another order, ~1e-16 a step.
  std::vector<double> a{1.0, -0.5}, b = a;
  for (int k = 0; k < 500; ++k) {
    EXPECT_EQ(by_hand.step(k * 0.01, 0.01, a).t, by_arkode.step(k * 0.01, 0.01, b).t);
    for (int i = 0; i < 2; ++i) ASSERT_NEAR(a[i], b[i], 1e-13 * std::max(1.0, std::abs(b[i]))) << "step " << k;
  }
}
