// docs/specification.md §6, [R]: the roll channel's analytic design with k_ωx = 0.51, T_ωx = 0.67 s ([R] (12)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "landsim/control/roll_design.hpp"
#include "landsim/stability/hurwitz.hpp"
#include "landsim/stability/step_response.hpp"

namespace ctl = landsim::control;
namespace st = landsim::stability;

namespace {
const ctl::RollRatePlant kPlant{0.51, 0.67};
}

// [R] (10), (11): the static loop is 1/(T_ωx p + 1)²: no overshoot.
TEST(RollDesign, StaticLoopIsCriticallyDamped) {
  const auto g = ctl::static_roll_gains(kPlant);
  EXPECT_NEAR(g.k_dgamma, 1 / (0.51 * 0.67), 1e-12);
  EXPECT_NEAR(g.k_gammadot, 1 / 0.51, 1e-12);
  const auto w = ctl::static_roll_loop(kPlant, g);
  ASSERT_TRUE(st::is_hurwitz(w.den));
  const double c = w.den[0];  // normalise: T²p² + 2Tp + 1
  EXPECT_NEAR(w.den[2] / c, 0.67 * 0.67, 1e-12);
  EXPECT_NEAR(w.den[1] / c, 2 * 0.67, 1e-12);
  EXPECT_LT(st::step_metrics(w, 20).overshoot, 1e-6);
}

// [R] (14), (26): the integral loop; its denominator divides by the numerator without remainder, leaving
// T²p² + 2·0.86·T p + 1 ((17), (18)); overshoot e^{−πξ̂/√(1−ξ̂²)} ≈ 0.5 % ((23)); k_γ / k_i = 1.72 T ((26)).
TEST(RollDesign, IntegralLoopReducesToTheDesiredSecondOrder) {
  const auto s = ctl::static_roll_gains(kPlant);
  const auto g = ctl::integral_roll_gains(kPlant);
  EXPECT_NEAR(g.k_i, 0.28 / (0.51 * 0.67 * 0.67), 1e-12);
  EXPECT_NEAR(g.k_gamma, 0.4816 / (0.51 * 0.67), 1e-12);
  EXPECT_NEAR(g.k_gamma / g.k_i, 1.72 * 0.67, 1e-12);
  const auto w = ctl::integral_roll_loop(kPlant, s, g);
  ASSERT_TRUE(st::is_hurwitz(w.den));
  const st::Division d = st::divide(w.den, w.num);
  EXPECT_NEAR(d.remainder[0], 0.0, 1e-12);
  const double c = d.quotient[0];
  EXPECT_NEAR(d.quotient[2] / c, 0.67 * 0.67, 1e-12);
  EXPECT_NEAR(d.quotient[1] / c, 2 * 0.86 * 0.67, 1e-12);
  EXPECT_NEAR(100 * st::step_metrics(w, 30).overshoot, 100 * std::exp(-M_PI * 0.86 / std::sqrt(1 - 0.86 * 0.86)), 1e-3);
  // (23) asks ≤ 0.5 %; the rounded ξ̂ = 0.86 of (24) gives 0.502 % (0.5 % exactly needs ξ̂ = 0.8601).
  EXPECT_LT(100 * st::step_metrics(w, 30).overshoot, 0.51);
}

// [R] (31), (32), Fig. 5: switching at Δγ0 = −1.39 T ωx0, the free motion g(t) dips about 1 % below the new
// equilibrium ("the real motion overshoots by 1 % of Δγ0").
TEST(RollDesign, SwitchToTheIntegralLoopOvershootsAboutOnePercent) {
  EXPECT_NEAR(ctl::switch_bank_error(kPlant, 1.0), -1.39 * 0.67, 0.01 * 0.67);
  const st::Response g = st::impulse_response(ctl::switch_free_motion(kPlant), 15.0);
  EXPECT_NEAR(g.y.front(), 1.0, 1e-12);  // g(0) = Δγ0
  const double dip = -*std::min_element(g.y.begin(), g.y.end());
  std::printf("switch transient: undershoot %.2f %% of Δγ0 (paper: 1 %%)\n", 100 * dip);
  EXPECT_GT(dip, 0.005);
  EXPECT_LT(dip, 0.015);
}

// [R] (33)–(37): with actuators the integral loop overshoots more ([R]: 4 %); lowering k_i to 0.14/(k T²) and
// taking kγ from (36) restores the divisibility ([R]: 1.2 %). Our actuators (docs): servo 0.05 s / 0.7, booster 0.1 s.
TEST(RollDesign, ActuatorsAndTheReductionCondition) {
  const auto s = ctl::static_roll_gains(kPlant);
  const auto g = ctl::integral_roll_gains(kPlant);
  const ctl::RollActuators a;
  // Without actuator lags (34) is (14) times p² … : check the structure against (14) with vanishing constants.
  const auto ideal = ctl::integral_roll_loop(kPlant, s, g, {1e-9, 0.7, 1e-9});
  const auto reference = ctl::integral_roll_loop(kPlant, s, g);
  for (int k = 0; k <= 3; ++k) EXPECT_NEAR(ideal.den[k], reference.den[k], 1e-6) << k;
  const auto with = ctl::integral_roll_loop(kPlant, s, g, a);
  ASSERT_TRUE(st::is_hurwitz(with.den));
  const double k_i = 0.14 / (kPlant.k_wx * kPlant.t_wx * kPlant.t_wx);
  const double k_gamma = ctl::compensating_roll_gain(kPlant, s, k_i, a);
  const auto corrected = ctl::integral_roll_loop(kPlant, s, {k_i, k_gamma}, a);
  ASSERT_TRUE(st::is_hurwitz(corrected.den));
  EXPECT_NEAR(st::divide(corrected.den, corrected.num).remainder[0], 0.0, 1e-9);  // (35) holds
  const double o_ideal = 100 * st::step_metrics(ctl::integral_roll_loop(kPlant, s, g), 30).overshoot;
  const double o_with = 100 * st::step_metrics(with, 30).overshoot;
  const double o_corr = 100 * st::step_metrics(corrected, 30).overshoot;
  std::printf("integral roll loop: ideal %.2f %%, with actuators %.2f %% ([R] 4 %%), k_i = %.3f, kγ (36) = %.3f: %.2f %% "
              "([R] k_i 0.418, kγ 0.603: 1.2 %%)\n", o_ideal, o_with, k_i, k_gamma, o_corr);
  EXPECT_GT(o_with, o_ideal);  // the actuators' lag adds overshoot
  EXPECT_LT(o_corr, o_with);   // and the reduction of (36) takes it back
}
