// docs/specification.md §15: the touchdown state against the tolerances — each one detected on its own — and the
// approach monitor.
#include <gtest/gtest.h>

#include "landsim/sim/touchdown_evaluation.hpp"

using namespace landsim;

namespace {

// A good touchdown: 300 m past the threshold, on the centreline, 0.8 m/s, 6° nose up, wings level.
sim::Sample good() {
  sim::Sample s;
  s.x = State::Zero();
  s.x[kTheta] = 6 * units::kDeg;
  s.climb_rate = -0.8;
  s.airspeed = 70;
  return s;
}

}  // namespace

TEST(TouchdownEvaluation, AGoodLandingIsWithinTheTolerances) {
  const auto r = sim::evaluate_touchdown(good(), {});
  EXPECT_TRUE(r.within_tolerances());
  EXPECT_DOUBLE_EQ(r.past_threshold, 300.0);
  EXPECT_DOUBLE_EQ(r.sink_rate, 0.8);
}

TEST(TouchdownEvaluation, EachToleranceIsChecked) {
  struct Case {
    int index;
    double value;
    double climb_rate;
    const char* says;
  };
  const Case cases[] = {
      {kXg, -250, -0.8, "m past the threshold"},  // 50 m past: short
      {kXg, 600, -0.8, "m past the threshold"},   // 900 m past: long
      {kZg, 16, -0.8, "lateral offset"},
      {kZg, 0, -3.2, "sink rate 3.20 m/s > 3.05 m/s"},
      {kTheta, -0.01, -0.8, "pitch"},
      {kTheta, 12 * units::kDeg, -0.8, "pitch"},
      {kGamma, -7 * units::kDeg, -0.8, "bank"},
      {kPsi, 6 * units::kDeg, -0.8, "heading error"},
  };
  for (const Case& c : cases) {
    sim::Sample s = good();
    s.x[c.index] = c.value;
    s.climb_rate = c.climb_rate;
    const auto r = sim::evaluate_touchdown(s, {});
    ASSERT_EQ(r.violations.size(), 1u) << c.says;
    EXPECT_NE(r.violations[0].find(c.says), std::string::npos) << r.violations[0];
  }
}

// Issue 17: why a landing is outside the tolerances. make demo's conventional takeover: 11.49° at 59.5 m/s after a
// 72 m/s approach — 24 kt slow; the same pitch at the approach speed, or a hard landing, has no cause it can name.
TEST(TouchdownEvaluation, ANoseHighTouchdownWellBelowTheApproachSpeedIsExplained) {
  sim::Sample s = good();
  s.x[kTheta] = 11.49 * units::kDeg;
  s.airspeed = 59.5;
  const auto slow = sim::touchdown_causes(sim::evaluate_touchdown(s, {}), 72.0);
  ASSERT_EQ(slow.size(), 1u);
  EXPECT_NE(slow[0].find("24 kt below the approach speed of 140 kt"), std::string::npos) << slow[0];
  s.airspeed = 70;
  const auto at_speed = sim::touchdown_causes(sim::evaluate_touchdown(s, {}), 72.0);
  ASSERT_EQ(at_speed.size(), 1u);
  EXPECT_NE(at_speed[0].find("shows no cause"), std::string::npos) << at_speed[0];
  sim::Sample hard = good();
  hard.climb_rate = -3.5;
  hard.x[kTheta] = 11.49 * units::kDeg;
  hard.airspeed = 59.5;
  const auto both = sim::touchdown_causes(sim::evaluate_touchdown(hard, {}), 72.0);
  ASSERT_EQ(both.size(), 2u);  // the pitch explained, the sink rate not
  EXPECT_NE(both[1].find("for the other limits"), std::string::npos) << both[1];
  EXPECT_TRUE(sim::touchdown_causes(sim::evaluate_touchdown(good(), {}), 72.0).empty());
}

// A float or a hard landing after the pilot's own flare in turbulence is his flare law's (TakeoverFlare.*); in calm
// air, or flown by the autoland, the state shows no cause.
TEST(TouchdownEvaluation, ALongOrHardLandingAfterThePilotsFlareInTurbulenceIsExplained) {
  sim::Sample s = good();
  s.x[kXg] = 700.0;  // 1000 m past the threshold
  s.climb_rate = -3.5;
  const auto pilots = sim::touchdown_causes(sim::evaluate_touchdown(s, {}), 72.0, true);
  ASSERT_EQ(pilots.size(), 1u);  // both limits are the flare's
  EXPECT_NE(pilots[0].find("the pilot flew his own flare in turbulence"), std::string::npos) << pilots[0];
  const auto autoland = sim::touchdown_causes(sim::evaluate_touchdown(s, {}), 72.0, false);
  ASSERT_EQ(autoland.size(), 1u);
  EXPECT_NE(autoland[0].find("shows no cause"), std::string::npos) << autoland[0];
  sim::Sample crabbed = good();
  crabbed.x[kPsi] = 6.0 * units::kDeg;  // not a flare's limit
  const auto heading = sim::touchdown_causes(sim::evaluate_touchdown(crabbed, {}), 72.0, true);
  ASSERT_EQ(heading.size(), 1u);
  EXPECT_NE(heading[0].find("shows no cause"), std::string::npos) << heading[0];
}

TEST(TouchdownEvaluation, TheMonitorSeesGlideslopeDeviationLoadFactorAndBankLimit) {
  sim::ApproachMonitor m;
  sim::Sample s = good();
  s.x[kXg] = -2000;
  s.gear_height = 100;
  s.x[kYg] = 2000 * std::tan(3 * units::kDeg) - 30;  // 30 m below the glideslope, not yet captured: not counted
  m.add(s);
  EXPECT_EQ(m.max_glideslope_deviation(), 0);
  s.x[kYg] = 2000 * std::tan(3 * units::kDeg) + 4;  // crossed it: 4 m above the glideslope
  s.normal_load_factor = 1.2;
  s.x[kGamma] = 40 * units::kDeg;  // F(100 m) = 30°
  m.add(s);
  EXPECT_NEAR(m.max_glideslope_deviation(), 4, 1e-9);
  EXPECT_DOUBLE_EQ(m.peak_load_factor(), 1.2);
  EXPECT_EQ(m.bank_limit_exceedances(), 1);
}
