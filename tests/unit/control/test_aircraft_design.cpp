// docs/specification.md §5, §6: the loops of [L] and [R] designed for the B747 at the approach condition (NASA CR-2144
// condition 2): the identified dynamics agree with the full linearization's modes, and every closed loop is Hurwitz.
#include <gtest/gtest.h>

#include <cstdio>

#include "airframe/b747_fixture.hpp"
#include "landsim/airframe/modes.hpp"
#include "landsim/airframe/trim.hpp"
#include "landsim/control/aircraft_design.hpp"

using namespace landsim;

TEST(AircraftDesign, ApproachConditionLoopsAreHurwitz) {
  airframe::TrimRequest req;
  req.airspeed = 85.0735;
  const auto& ac = b747();
  const auto& cfg = ac.configuration("approach_flaps20");
  const airframe::TrimResult t = airframe::trim(ac, cfg, req);
  const airframe::Linearization lin = airframe::jacobians(t.x, t.u, req.environment, ac, cfg);
  const airframe::ModalAnalysis m = airframe::modes(lin);
  const control::AutopilotDesign d = control::design_autopilot(lin, t.x);
  // The short-period approximation is close to the full block's short period; the roll subsidence likewise.
  EXPECT_NEAR(1.0 / d.aircraft.t, m.short_period.natural_frequency(), 0.05 * m.short_period.natural_frequency());
  EXPECT_NEAR(d.aircraft.xi, m.short_period.damping_ratio(), 0.05 * m.short_period.damping_ratio());
  EXPECT_NEAR(-1.0 / d.roll.t_wx, m.roll.eigenvalue.real(), 0.15 * std::abs(m.roll.eigenvalue.real()));
  EXPECT_GT(d.aircraft.k_ny, 0);  // a nose-up elevator pulls g
  EXPECT_GT(d.roll.k_wx, 0);      // a positive aileron rolls right
  EXPECT_GT(d.pitch_damper, 0);   // ξ ≈ 0.63 < 1: the damper of [L] (23) is needed
  EXPECT_NEAR(d.damped.xi, 1.0, 1e-9);
  for (const auto& l : d.loops) {
    double sum = 0;
    for (double mu : l.margins) sum += mu;
    std::printf("%-28s Hurwitz %d  overshoot %5.2f %%  settling %6.2f s  sum mu %.3f\n", l.name.c_str(), l.hurwitz,
                100 * l.overshoot, l.settling_time, sum);
    EXPECT_TRUE(l.hurwitz) << l.name;
    for (double mu : l.margins) EXPECT_LT(mu, 1.0) << l.name;  // [H] (4.5), necessary
  }
}
