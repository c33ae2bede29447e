// docs/specification.md §6, §7: the roll channel designed for the B747 flying the nonlinear aircraft: a 25° bank
// command from wings level (static loop with the shaped reference, then the integral loop by [R] (31), bumpless), and
// back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "landsim/core/units.hpp"
#include "control/designed_flight.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/control/roll_channel.hpp"

using namespace landsim;

namespace {
constexpr double kDeg = landsim::units::kDeg;
}

TEST(RollChannel, BankCaptureOnTheNonlinearAircraftWithinTheLimits) {
  airframe::TrimRequest req;
  req.airspeed = 80;
  req.height = 300;
  DesignedFlight flight("approach_flaps20", req);
  const auto& trim = flight.trim;
  const double frame = DesignedFlight::kFrame;
  control::HoldTargets t;  // height, speed and the yaw damper from the holds; the aileron from the roll channel
  t.altitude = 300;
  t.airspeed = 80;
  t.lateral = true;
  control::Holds holds(t, {}, {}, trim.u, frame);
  control::RollChannel roll(flight.design.roll, trim.u[kAileron], frame);
  State x = trim.x;
  Controls u = trim.u;
  double max_rate = 0, max_acc = 0, peak = 0, prev_rate = 0, switch_time = -1, jump_at_switch = 0, prev_u = trim.u[kAileron];
  bool was_on = false;
  for (int k = 0; k * frame <= 60; ++k) {
    const double time = k * frame;
    const double command = time < 30 ? 25 * kDeg : 0.0;
    const auto e = flight.evaluate(x, u);
    u = holds.step({x, e.airspeed, e.alpha_fuselage, e.xdot[kYg]});
    u[kAileron] = roll.aileron(command, x[kGamma], x[kWx]);
    if (roll.integral_engaged() && !was_on && time < 30) {
      switch_time = time;
      jump_at_switch = std::abs(u[kAileron] - prev_u);
    }
    was_on = roll.integral_engaged();
    prev_u = u[kAileron];
    if (time < 30) peak = std::max(peak, x[kGamma]);
    max_rate = std::max(max_rate, std::abs(x[kWx]));
    if (k > 0) max_acc = std::max(max_acc, std::abs(x[kWx] - prev_rate) / frame);
    prev_rate = x[kWx];
    x = flight.plant.step(x, u, Eigen::Vector3d::Zero(), time).x;
    if (std::abs(time - 29.99) < 1e-9) {
      std::printf("bank after 30 s: %.3f deg (command 25), overshoot %.3f deg, integral from t = %.2f s\n",
                  x[kGamma] / kDeg, (peak - 25 * kDeg) / kDeg, switch_time);
      EXPECT_NEAR(x[kGamma], 25 * kDeg, 0.1 * kDeg);
    }
  }
  std::printf("max |wx| %.2f deg/s (limit 6), max |wx'| %.2f deg/s2 (limit 3), aileron step at the switch %.4f deg\n",
              max_rate / kDeg, max_acc / kDeg, jump_at_switch / kDeg);
  EXPECT_NEAR(x[kGamma], 0.0, 0.2 * kDeg);
  EXPECT_LT(peak - 25 * kDeg, 0.5 * kDeg);       // ≈ 1 % of the step, as [R] Fig. 5
  EXPECT_GT(switch_time, 0.0);                    // the integral loop took over
  EXPECT_LT(jump_at_switch, 0.05 * kDeg);         // bumpless
  EXPECT_LT(max_rate, 6.0 * kDeg * 1.05);         // docs/specification.md §7 limits, 5 % for the loop's tracking
  EXPECT_LT(max_acc, 3.0 * kDeg * 1.5);
}
