// docs/specification.md §10: the allowable flare-height zone — the directed search on a trial function with a known
// answer, and on the nonlinear 747 flown by the modelled pilot: below H_min the sink rate is too high, above H_max the
// touchdown is too long, as the seed says.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "landsim/pilot/parameter_ranges.hpp"
#include "landsim/sim/flare_trial.hpp"

using namespace landsim;

namespace {

// Within for 10 ≤ H ≤ 10 + width(K_y), width largest at K_y = 0.01: too hard below, too long above.
pilot::FlareTrial synthetic(double h, control::FlareThrust law, double k_y) {
  const double width = 8.0 - 100.0 * std::abs(std::log(k_y / 0.01)) + (law == control::FlareThrust::kR2 ? 2.0 : 0.0);
  pilot::FlareTrial t;
  t.outcome = h < 10.0 ? pilot::FlareOutcome::kTooHard
              : h > 10.0 + width ? pilot::FlareOutcome::kTooLong
                                 : pilot::FlareOutcome::kWithin;
  return t;
}

}  // namespace

TEST(FlareZone, TheSearchFindsTheEdgesOfAKnownZone) {
  const auto z = pilot::find_flare_zone(synthetic, control::FlareThrust::kR1, 0.01);
  EXPECT_NEAR(z.h_min, 10.0, 0.1);
  EXPECT_NEAR(z.h_max, 18.0, 0.1);
  EXPECT_NEAR(z.relative_width(), 8.0 / 14.0, 0.02);
  EXPECT_LT(z.trials, 60);  // a scan and two bisections, not a grid at the tolerance
}

TEST(FlareZone, TheOptimumIsTheBestLawAndGain) {
  const auto best = pilot::optimise_flare(synthetic, {control::FlareThrust::kR1, control::FlareThrust::kR2},
                                          {0.001, 0.1});
  EXPECT_EQ(best.best.law, control::FlareThrust::kR2);
  EXPECT_NEAR(best.best.k_y, 0.01, 0.0005);
  EXPECT_NEAR(best.best.h_max, 20.0, 0.2);
}

TEST(FlareZone, OnThe747BelowTheZoneTheSinkIsTooHighAboveItTheTouchdownTooLong) {
  sim::FlareTrialSetup setup{
      sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/pilot_landing.yaml"),
      sim::flare_zone_tolerances()};
  const double k_y = pilot::kFlareRanges.gain.min;  // the seed's K_y = 0.075 (deg/m)
  const auto z = pilot::find_flare_zone(sim::flare_trials(setup), control::FlareThrust::kR2, k_y);
  std::printf("R2, K_y 0.075 deg/m: zone %.2f … %.2f m, H_opt %.2f m, ΔH/H_opt %.3f (%d flights)\n", z.h_min,
              z.h_max, z.optimum(), z.relative_width(), z.trials);
  ASSERT_FALSE(z.empty());
  const auto below = sim::fly_flare_trial(setup, z.h_min - 0.5, control::FlareThrust::kR2, k_y);
  const auto inside = sim::fly_flare_trial(setup, z.optimum(), control::FlareThrust::kR2, k_y);
  const auto above = sim::fly_flare_trial(setup, z.h_max + 0.5, control::FlareThrust::kR2, k_y);
  std::printf("  H_min − 0.5 m: %s, sink %.2f m/s; H_opt: sink %.2f m/s, %.0f m past; H_max + 0.5 m: %s, %.0f m past\n",
              pilot::to_string(below.outcome), below.sink_rate, inside.sink_rate, inside.past_threshold,
              pilot::to_string(above.outcome), above.past_threshold);
  EXPECT_EQ(below.outcome, pilot::FlareOutcome::kTooHard);
  EXPECT_EQ(inside.outcome, pilot::FlareOutcome::kWithin);
  EXPECT_EQ(above.outcome, pilot::FlareOutcome::kTooLong);
}

// The speed floor (docs/pilot-landing.md "The speed floor"): a flare that bleeds more than 10 kt below the approach
// speed is outside the zone at any height — the calm-air optimum without it (R1, K_y 0.162 deg/m, 36.2 m) touched
// down 17 kt slow; with it the optimum is the seed's own law and gain (R2, K_y 0.075 deg/m), from 32.4 m.
TEST(FlareZone, AFlareThatBleedsTheSpeedIsOutsideTheZone) {
  sim::FlareTrialSetup setup{
      sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/pilot_landing.yaml"),
      sim::flare_zone_tolerances()};
  const double approach = setup.scenario.vehicles.front().pilot->approach_speed;
  const double k_y = 0.162 * units::kDeg;
  const auto slow = sim::fly_flare_trial(setup, 36.2, control::FlareThrust::kR1, k_y);
  std::printf("R1, K_y 0.162 deg/m from 36.2 m: %s, %.1f m/s at touchdown (floor %.1f m/s), sink %.2f m/s\n",
              pilot::to_string(slow.outcome), slow.airspeed, approach - setup.max_speed_loss, slow.sink_rate);
  EXPECT_EQ(slow.outcome, pilot::FlareOutcome::kTooSlow);
  EXPECT_LT(slow.airspeed, approach - setup.max_speed_loss);
  setup.max_speed_loss = 1e9;  // no floor: the same flare is within
  EXPECT_EQ(sim::fly_flare_trial(setup, 36.2, control::FlareThrust::kR1, k_y).outcome, pilot::FlareOutcome::kWithin);
}

TEST(FlareZone, WithTheSpeedFloorTheOptimumIsTheSeedsLawAndGain) {
  sim::FlareTrialSetup setup{
      sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/pilot_landing.yaml"),
      sim::flare_zone_tolerances()};
  const auto best = pilot::optimise_flare(sim::flare_trials(setup),
                                          {control::FlareThrust::kR1, control::FlareThrust::kR2,
                                           control::FlareThrust::kR3, control::FlareThrust::kR4},
                                          {pilot::kFlareRanges.gain.min, pilot::kFlareRanges.gain.max});
  const auto& z = best.best;
  std::printf("optimum: R%d, K_y %.3f deg/m, zone %.2f … %.2f m, H_opt %.2f m, ΔH/H_opt %.3f\n",
              static_cast<int>(z.law) + 1, z.k_y / units::kDeg, z.h_min, z.h_max, z.optimum(), z.relative_width());
  EXPECT_EQ(z.law, control::FlareThrust::kR2);  // the seed's law (R4 ties: it never idles inside this zone)
  EXPECT_NEAR(z.k_y, pilot::kFlareRanges.gain.min, 1e-9);  // the seed's K_y, the range's lower end
  EXPECT_NEAR(z.optimum(), 32.4, 0.2);  // the scenarios' flare height
  for (double h : {z.h_min, z.optimum(), z.h_max}) {
    const auto t = sim::fly_flare_trial(setup, h, z.law, z.k_y);
    EXPECT_EQ(t.outcome, pilot::FlareOutcome::kWithin) << h;
    EXPECT_GE(t.airspeed, setup.scenario.vehicles.front().pilot->approach_speed - setup.max_speed_loss) << h;
  }
}
