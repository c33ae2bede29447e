// docs/specification.md §7, [Z]: the turn-start formula, read and checked against the turn geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "landsim/core/units.hpp"
#include "landsim/control/lateral_guidance.hpp"
#include "landsim/control/localizer_turn.hpp"
#include "landsim/control/longitudinal_design.hpp"

namespace ctl = landsim::control;

namespace {
constexpr double kDeg = landsim::units::kDeg;
}

TEST(LocalizerTurn, TheFirstTermIsThePrintedOne) {
  for (double v : {70.0, 80.0, 90.0})
    for (double a : {30.0, 45.0, 60.0, 90.0, 115.0}) {
      const double s_korr = std::sin((90.0 - a + 33.6 - 0.184 * v) * kDeg);  // Sкорр, V/3.6 = V in m/s
      EXPECT_NEAR(ctl::turn_start_offset(v, a * kDeg).turn, 0.177 * v * v * (1 - s_korr), 2e-3 * v * v) << v << " " << a;
    }
}

TEST(LocalizerTurn, KinematicTurnTendsToTheCircleAndGrowsWithTheRollIn) {
  const double v = 80.0, r = v * v / (landsim::kGravity * std::tan(30 * kDeg));
  for (double a : {30.0, 60.0, 115.0}) {
    EXPECT_NEAR(ctl::kinematic_turn_offset(v, a * kDeg, 30 * kDeg, 1e4), r * (1 - std::cos(a * kDeg)), 0.5) << a;
    EXPECT_GT(ctl::kinematic_turn_offset(v, a * kDeg, 30 * kDeg, 6 * kDeg), r * (1 - std::cos(a * kDeg)));
  }
}

// The comparison docs/autopilot-design.md tabulates: our reading of Zзад against the offset a turn at 30° bank,
// rolled in and out at the 6°/s limit of docs/specification.md §7, needs. The reading starts the turn 6–25 % earlier
// than the geometry needs from 60° up (the capture mode then finishes inside the linear zone), within 7 % at 45° (70,
// 80 m/s), and 6–41 % later at 30°.
TEST(LocalizerTurn, ReadingAgainstTheGeometry) {
  for (double v : {70.0, 80.0, 90.0})
    for (double a : {30.0, 45.0, 60.0, 90.0, 115.0}) {
      const double z = ctl::turn_start_offset(v, a * kDeg).total();
      const double need = ctl::kinematic_turn_offset(v, a * kDeg, 30 * kDeg, 6 * kDeg);
      std::printf("V %3.0f m/s  Δφ %5.1f°  Zзад %6.0f m  geometry %6.0f m  ratio %.2f\n", v, a, z, need, z / need);
      EXPECT_GT(z / need, 0.5);
      EXPECT_LT(z / need, 1.5);
    }
}

TEST(LocalizerTurn, BankLimitNearTheGround) {
  EXPECT_NEAR(ctl::bank_limit(100.0), 30 * kDeg, 1e-12);  // F(H) = 0.28 H + 2°
  EXPECT_NEAR(ctl::bank_limit(50.0), 16 * kDeg, 1e-12);
  EXPECT_NEAR(ctl::bank_limit(15.0), 6.2 * kDeg, 1e-12);
  EXPECT_NEAR(ctl::bank_limit(3.0), 6.2 * kDeg, 1e-12);   // held below 15 m
  EXPECT_NEAR(ctl::bank_limit(450.0), 30 * kDeg, 1e-12);
}
