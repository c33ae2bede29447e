// docs/specification.md §8: step-response metrics against the second-order closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "landsim/stability/polynomial.hpp"
#include "landsim/stability/step_response.hpp"

using landsim::stability::Polynomial;
namespace st = landsim::stability;

TEST(StepResponse, SecondOrderOvershootPeakAndSettling) {
  for (double z : {0.2, 0.5, 0.707, 0.9}) {
    const double t = 0.7;
    const st::StepMetrics m = st::step_metrics({Polynomial{1}, Polynomial{1, 2 * z * t, t * t}}, 40.0);
    EXPECT_NEAR(m.overshoot, std::exp(-M_PI * z / std::sqrt(1 - z * z)), 1e-6) << z;
    EXPECT_NEAR(m.peak_time, M_PI * t / std::sqrt(1 - z * z), 2e-3) << z;
    EXPECT_NEAR(m.final_value, 1.0, 1e-15);
  }
  // First order: no overshoot, 10–90 % rise T ln 9, 2 % settling T ln 50.
  const st::StepMetrics f = st::step_metrics({Polynomial{1}, Polynomial{1, 2.0}}, 30.0);
  EXPECT_EQ(f.overshoot, 0.0);
  EXPECT_NEAR(f.rise_time, 2.0 * std::log(9.0), 3e-3);
  EXPECT_NEAR(f.settling_time, 2.0 * std::log(50.0), 3e-3);
}

TEST(Polynomial, DivisionLeavesTheRemainder) {
  const Polynomial n = Polynomial{2, 1} * Polynomial{1, 3, 1} + Polynomial{0.5};
  const st::Division d = st::divide(n, Polynomial{2, 1});
  EXPECT_NEAR(d.quotient[0], 1, 1e-15);
  EXPECT_NEAR(d.quotient[1], 3, 1e-15);
  EXPECT_NEAR(d.quotient[2], 1, 1e-15);
  EXPECT_NEAR(d.remainder[0], 0.5, 1e-15);
  EXPECT_EQ(d.remainder.degree(), 0);
}
