// docs/specification.md §5: the loops designed for the B747 (libs/control/aircraft_design) flying the nonlinear
// aircraft: a height step in still air, speed held by the autothrottle of the holds. The linear design predicts 5.2 %
// overshoot; the nonlinear aircraft gives 9.5 % (docs/autopilot-design.md, "Flown"): asserted below 12 %. With the
// throttle frozen it gives the linear design's overshoot: the difference is the autothrottle's thrust, which the
// ny/Vy/H design (speed constant, thrust not an input) does not model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/designed_flight.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/control/trajectory_autopilot.hpp"

using namespace landsim;

namespace {

struct Flight {
  std::vector<double> t, h, elevator, ny;
};

// ny_reference_error: the autopilot's ny reference off the trim's by that much (a load-factor sensor bias, a wrong
// trim); height_integral: false flies the design without its height integral (issue 17).
Flight height_step(double from, double to, double seconds, bool autothrottle_on = true, double ny_reference_error = 0,
                   bool height_integral = true) {
  airframe::TrimRequest req;
  req.airspeed = 80;
  req.height = from;
  DesignedFlight flight("approach_flaps20", req);
  const auto& trim = flight.trim;
  const double frame = DesignedFlight::kFrame;
  control::HoldTargets speed_only;
  speed_only.airspeed = 80;
  control::Holds autothrottle(speed_only, {}, {}, trim.u, frame);
  control::AutopilotDesign design = flight.design;
  if (!height_integral) design.k_h_integral = 0;
  control::LongitudinalAutopilot ap(design, trim.u[kElevator], flight.ny_trim + ny_reference_error, frame);
  State x = trim.x;
  Controls u = trim.u;
  Flight f;
  for (int k = 0; k * frame <= seconds; ++k) {
    const auto e = flight.evaluate(x, u);  // with u_{k−1}: the measured ny lags a frame
    u = autothrottle.step({x, e.airspeed, e.alpha_fuselage, e.xdot[kYg]});
    if (!autothrottle_on) u[kThrottle] = trim.u[kThrottle];
    u[kElevator] = ap.elevator({x[kYg], e.xdot[kYg], e.normal_load_factor, x[kWz]}, to);
    f.t.push_back(k * frame);
    f.h.push_back(x[kYg]);
    f.elevator.push_back(u[kElevator]);
    f.ny.push_back(e.normal_load_factor);
    x = flight.plant.step(x, u, Eigen::Vector3d::Zero(), k * frame).x;
  }
  return f;
}

}  // namespace

// A 10 m step stays inside the climb-rate limit (k_H · 10 m = 1.9 m/s): the linear regime of the design.
// A 30 m step saturates the climb-rate command at 5 m/s first.
TEST(TrajectoryAutopilot, HeightStepsOnTheNonlinearAircraft) {
  struct Case {
    double step, max_overshoot;
  };
  for (const Case c : {Case{10, 0.12}, Case{30, 0.12}}) {
    const Flight f = height_step(300, 300 + c.step, 90);
    const double target = 300 + c.step;
    const double peak = *std::max_element(f.h.begin(), f.h.end());
    double settled = 0;
    for (std::size_t k = 0; k < f.h.size(); ++k)
      if (std::abs(f.h[k] - target) > 0.02 * c.step) settled = f.t[k];
    std::printf("height step 300 -> %.0f m: overshoot %.2f m (%.1f %%), settled (2 %%) at %.1f s, final %.3f m\n",
                target, peak - target, 100 * (peak - target) / c.step, settled, f.h.back());
    EXPECT_NEAR(f.h.back(), target, 0.01 * c.step);
    EXPECT_LT(peak - target, c.max_overshoot * c.step);
    EXPECT_LT(settled, 60);
    for (double ny : f.ny) EXPECT_LT(std::abs(ny - 1), 0.3);  // a gentle manoeuvre for a transport
  }
}

TEST(TrajectoryAutopilot, WithTheThrottleFrozenAHeightStepOvershootsAsTheLinearDesign) {
  const Flight f = height_step(300, 310, 60, false);
  const double overshoot = (*std::max_element(f.h.begin(), f.h.end()) - 310) / 10;
  std::printf("height step 300 -> 310 m, throttle frozen: overshoot %.1f %% (linear design 5.2 %%)\n", 100 * overshoot);
  EXPECT_NEAR(overshoot, 0.052, 0.01);
}

// Issue 17: a reference error of 0.02 in ny (the load-factor sensor's bias, say) is a constant disturbance inside
// the Vy loop: without the height integral the H hold settles Δny / (k_Vy k_H) ≈ 3 m off its height, with it on the
// height (its time constant four settling times: about 70 s).
TEST(TrajectoryAutopilot, TheHeightIntegralTakesOutALoadFactorReferenceError) {
  const Flight without = height_step(300, 300, 400, true, 0.02, false), with = height_step(300, 300, 400, true, 0.02);
  std::printf("holding 300 m with a ny reference 0.02 off: %.2f m without the height integral, %.3f m with it\n",
              without.h.back() - 300, with.h.back() - 300);
  EXPECT_GT(std::abs(without.h.back() - 300), 2.0);
  EXPECT_LT(std::abs(with.h.back() - 300), 0.1);
  const double worst = std::max(*std::max_element(with.h.begin(), with.h.end()) - 300,
                                300 - *std::min_element(with.h.begin(), with.h.end()));
  EXPECT_LT(worst, std::abs(without.h.back() - 300) + 0.5);  // no worse on the way than the offset it takes out
}

TEST(TrajectoryAutopilot, NeedsExactlyOneCommand) {
  airframe::TrimRequest req;
  req.airspeed = 80;
  const DesignedFlight flight("approach_flaps20", req);
  control::LongitudinalAutopilot ap(flight.design, 0, 1, DesignedFlight::kFrame);
  EXPECT_THROW(ap.elevator({0, 0, 1, 0}, std::nullopt), std::invalid_argument);
  EXPECT_THROW(ap.elevator({0, 0, 1, 0}, 10.0, 1.0), std::invalid_argument);
}
