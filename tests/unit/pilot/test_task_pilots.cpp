// docs/specification.md §9 ([A] §3): the glideslope, flare and lateral pilots — their signs, ranges and bumpless
// starts.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "landsim/core/constants.hpp"
#include "landsim/core/units.hpp"
#include "landsim/pilot/flare_pilot.hpp"
#include "landsim/pilot/glideslope_pilot.hpp"
#include "landsim/pilot/lateral_pilot.hpp"
#include "landsim/pilot/parameter_ranges.hpp"

namespace lp = landsim::pilot;
using lp::CompensatoryParameters;

namespace {
constexpr double kDt = 0.01;
constexpr double kTrim = -0.089;  // rad, about the seed's Table 1 δB
const CompensatoryParameters kSeedPilot{2.0, 0.2, 0.2, 0.01};

std::string error_of(const CompensatoryParameters& p, const lp::ParameterRanges& r, const char* task) {
  try {
    lp::validate(p, r, task);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(GlideslopePilot, OnTheGlideslopeHoldsTrimAboveItPushes) {
  lp::GlideslopePilot pilot(kSeedPilot, kDt, kTrim);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(pilot.elevator(300.0, 300.0), kTrim);
  double d = 0.0;
  for (int k = 0; k < 6000; ++k) d = pilot.elevator(305.0, 300.0);  // 5 m high
  EXPECT_NEAR(d, kTrim + 5.0 * kSeedPilot.gain, 1e-9);            // δB up: trailing edge down, nose down
}

TEST(GlideslopePilot, TakeoverStartsFromTheCurrentElevator) {
  lp::GlideslopePilot pilot(kSeedPilot, kDt, kTrim);
  pilot.take_over(-0.12, 296.0, 300.0);
  EXPECT_NEAR(pilot.elevator(296.0, 300.0), -0.12, 1e-15);
  // then relaxes towards δB_trim + K·Δh = −0.129 at the rate (−0.129 + 0.12)/T_D: no jump.
  EXPECT_NEAR(pilot.elevator(296.0, 300.0), -0.12, 0.009 / kSeedPilot.td * kDt * 1.01);
}

TEST(GlideslopePilot, RangesOfSpecNineAreEnforcedByName) {
  const auto bad = [](CompensatoryParameters p) { EXPECT_THROW(lp::GlideslopePilot(p, kDt, kTrim), std::invalid_argument); };
  bad({2.0, 0.7, 0.2, 0.01});
  bad({6.0, 0.2, 0.2, 0.01});
  bad({0.05, 0.2, 0.2, 0.01});
  bad({2.0, 0.2, 1.5, 0.01});
  bad({2.0, 0.2, 0.2, -0.01});
  const std::string t1 = error_of({2.0, 0.7, 0.2, 0.01}, lp::kGlideslopeRanges, "glideslope pilot");
  EXPECT_NE(t1.find("glideslope pilot: T1 = 0.7 s is outside 0.01…0.5 s"), std::string::npos) << t1;
  EXPECT_NE(error_of({6.0, 0.2, 0.2, 0.01}, lp::kGlideslopeRanges, "g").find("T_D = 6 s"), std::string::npos);
  EXPECT_NE(error_of({2.0, 0.2, 0.2, 0.0}, lp::kGlideslopeRanges, "g").find("K = 0"), std::string::npos);
  EXPECT_NE(error_of({2.0, 0.2, 0.2, 0.06}, lp::kFlareRanges, "flare pilot").find("flare pilot: K = 0.06"),
            std::string::npos);
  EXPECT_TRUE(lp::within(kSeedPilot, lp::kGlideslopeRanges));
  EXPECT_FALSE(lp::within({2.0, 0.2, 0.2, 0.001}, lp::kFlareRanges));  // below 0.075 deg/m
}

TEST(FlarePilot, StartsAtTrimAtTheFlareHeightAndPullsBelowIt) {
  const double h_flare = 19.3, sink = 3.7;  // m, m/s
  const double k_y = 0.5 * landsim::units::kDeg;  // rad/m (the seed's 0.5 deg/m)
  lp::FlarePilot pilot({2.0, 0.2, 0.2, k_y}, kDt, h_flare, kTrim);
  EXPECT_EQ(pilot.elevator(h_flare), kTrim);
  double d = kTrim;
  for (int k = 1; k < 300; ++k) {
    const double next = pilot.elevator(h_flare - sink * k * kDt);
    EXPECT_LE(next, d + 1e-15);  // monotone pull: trailing edge up, nose up
    EXPECT_LT(d - next, k_y * sink * kDt);  // and smooth: no jump at the start
    d = next;
  }
  EXPECT_LT(d, kTrim - 0.01);
  EXPECT_THROW(lp::FlarePilot({2.0, 0.2, 0.2, 3.5 * landsim::units::kDeg}, kDt, h_flare, kTrim), std::invalid_argument);
}

TEST(FlarePilot, TakeoverFromTheGlideslopePilotsElevatorIsBumpless) {
  lp::FlarePilot pilot({2.0, 0.2, 0.2, 0.3 * landsim::units::kDeg}, kDt, 19.3, kTrim);
  pilot.take_over(-0.095, 19.3);
  EXPECT_NEAR(pilot.elevator(19.3), -0.095, 1e-15);
}

TEST(LateralPilot, RightOfTheCentrelineBanksLeftWithinTheLimit) {
  lp::LateralPilot pilot({0.3, 6.0, 0.2, 0.005}, kDt, 25.0 * landsim::units::kDeg);
  double bank = 0.0;
  for (int k = 0; k < 3000; ++k) bank = pilot.bank_command(20.0);  // steady 20 m right
  EXPECT_NEAR(bank, -20.0 * 0.005, 1e-9);
  for (int k = 0; k < 3000; ++k) bank = pilot.bank_command(500.0);
  EXPECT_EQ(bank, -25.0 * landsim::units::kDeg);
  pilot.take_over(0.1, -30.0);
  EXPECT_NEAR(pilot.bank_command(-30.0), 0.1, 1e-15);
}

TEST(LateralPilot, ClosesTheLoopOnTheCentreline) {
  // Kinematic check of the signs: γ follows γ_cmd with a 1 s lag, Z̈ = g·tan γ (γ > 0 turns right, towards +Zg).
  lp::LateralPilot pilot({0.3, 6.0, 0.2, 0.005}, kDt);
  double z = 50.0, vz = 0.0, bank = 0.0, peak_bank = 0.0;
  for (int k = 0; k < 12000; ++k) {
    const double cmd = pilot.bank_command(z);
    bank += (cmd - bank) * kDt / 1.0;
    vz += landsim::kGravity * std::tan(bank) * kDt;
    z += vz * kDt;
    peak_bank = std::max(peak_bank, std::abs(bank));
  }
  EXPECT_LT(std::abs(z), 1.0);
  EXPECT_LT(peak_bank, 30.0 * landsim::units::kDeg);
}
