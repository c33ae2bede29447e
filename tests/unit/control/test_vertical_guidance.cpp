// docs/specification.md §5: the designed loops fly the nonlinear B747 down the glideslope and through a flare to
// touchdown: the vertical guidance (libs/control/vertical_guidance) feeding the trajectory autopilot's Vy loop, still
// air.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "landsim/core/units.hpp"
#include "control/designed_flight.hpp"
#include "landsim/airframe/touchdown.hpp"
#include "landsim/airframe/trim.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/control/trajectory_autopilot.hpp"
#include "landsim/control/vertical_guidance.hpp"

using namespace landsim;

namespace {
constexpr double kDeg = landsim::units::kDeg;
}

TEST(VerticalGuidance, GlideslopeAndFlareToTouchdownOnTheNonlinearAircraft) {
  airframe::TrimRequest req;
  req.airspeed = 72.0;  // 140 kt, the default scenario's approach speed
  req.flight_path = -3.0 * kDeg;
  req.height = 300;
  req.x = -300 / std::tan(3 * kDeg) + 60;  // 60 m past the glideslope: 3 m below it, to be captured
  DesignedFlight flight("landing_flaps30", req);
  const auto& trim = flight.trim;
  const auto& design = flight.design;
  const double frame = DesignedFlight::kFrame;
  control::HoldTargets t;
  t.airspeed = 72.0;
  t.lateral = true;  // wings level, yaw damper
  control::Holds holds(t, {}, {}, trim.u, frame);
  control::LongitudinalAutopilot ap(design, trim.u[kElevator], flight.ny_trim, frame);
  const nav::IlsGeometry ils;
  control::VerticalGuidance guidance(design.k_h, ils, {});
  State x = trim.x;
  Controls u = trim.u;
  double worst_track = 0, throttle_at_flare = -1;
  bool touchdown = false;
  double time = 0;
  for (int k = 0; k < 20000 && !touchdown; ++k) {
    time = k * frame;
    const auto e = flight.evaluate(x, u);
    const Eigen::Vector3d position(x[kXg], x[kYg], x[kZg]);
    const control::VerticalInput in{time, x[kXg], e.xdot[kXg], x[kYg], airframe::main_gear_height(x, flight.ac), e.xdot[kYg],
                                    nav::ils_deviation(position, ils)};
    const double vy_cmd = guidance.climb_rate_command(in);
    u = holds.step({x, e.airspeed, e.alpha_fuselage, e.xdot[kYg]});
    if (guidance.mode() == control::VerticalMode::kFlare) {  // R2: the throttle held from the flare start
      if (throttle_at_flare < 0) throttle_at_flare = u[kThrottle];
      u[kThrottle] = throttle_at_flare;
    } else if (time > 20) {
      worst_track = std::max(worst_track, std::abs(in.ils.glideslope) * (ils.glideslope_x - x[kXg]));
    }
    u[kElevator] = ap.elevator({x[kYg], e.xdot[kYg], e.normal_load_factor, x[kWz]}, std::nullopt, vy_cmd,
                                 guidance.climb_rate_command_rate());
    const auto next = flight.plant.step(x, u, Eigen::Vector3d::Zero(), time);
    x = next.x;
    touchdown = next.touchdown;
  }
  ASSERT_TRUE(touchdown);
  const auto e = flight.evaluate(x, u);
  const double sink = -e.xdot[kYg];
  std::printf("glideslope tracking (after 20 s) within %.2f m; flare from %.1f s; touchdown at t = %.1f s, "
              "X = %.0f m, sink %.2f m/s, pitch %.2f deg, airspeed %.1f m/s\n",
              worst_track, *guidance.flare_start(), time, x[kXg], sink, x[kTheta] / kDeg, e.airspeed);
  EXPECT_LT(worst_track, 1.0);
  EXPECT_LT(sink, 1.5);               // well inside the structural 3.05 m/s (docs/specification.md §15)
  EXPECT_GT(sink, 0.2);               // no floating
  EXPECT_GT(x[kXg], -100.0);          // not short of the aim point's zone
  EXPECT_LT(x[kXg], 700.0);           // nor long
  EXPECT_GT(x[kTheta], 0.0);          // main gear first
}

// docs/specification.md §13: the capture path's interpolation and the capture mode's command, Vy = (dH/dXg)·Ẋg + k_H
// (H_path − H), with d²H/dXg²·Ẋg² as the command rate, until the path's end; then the glideslope law.
TEST(VerticalGuidance, CapturePathModeFliesThePathThenTheGlideslope) {
  const control::CapturePath path{{-1000, -900, -800}, {450, 448, 443}, {0.0, -0.03, -0.05}};
  const auto mid = path.at(-950);
  EXPECT_DOUBLE_EQ(mid.height, 449);
  EXPECT_DOUBLE_EQ(mid.slope, -0.015);
  EXPECT_DOUBLE_EQ(mid.curvature, -0.03 / 100);
  EXPECT_DOUBLE_EQ(path.at(-2000).height, 450);  // held at the ends, no curvature there
  EXPECT_DOUBLE_EQ(path.at(-2000).curvature, 0);
  EXPECT_DOUBLE_EQ(path.at(0).slope, -0.05);

  const nav::IlsGeometry ils;
  const double k_h = 0.2, v = 70;
  control::VerticalGuidance guidance(k_h, ils, {}, path);
  EXPECT_EQ(guidance.mode(), control::VerticalMode::kCapture);
  const auto input = [&](double x, double h) {
    return control::VerticalInput{0, x, v, h, h, 0, nav::ils_deviation({x, h, 0}, ils)};
  };
  EXPECT_DOUBLE_EQ(guidance.climb_rate_command(input(-950, 448)), -0.015 * v + k_h * 1.0);
  EXPECT_DOUBLE_EQ(guidance.climb_rate_command_rate(), -0.03 / 100 * v * v);
  const double on_glideslope = guidance.climb_rate_command(input(-790, nav::glideslope_height(-790, ils)));
  EXPECT_EQ(guidance.mode(), control::VerticalMode::kGlideslope);
  EXPECT_NEAR(on_glideslope, -v * std::tan(ils.glideslope_angle), 1e-9);
  EXPECT_DOUBLE_EQ(guidance.climb_rate_command_rate(), 0);
  EXPECT_THROW(control::CapturePath{}.at(0), std::logic_error);
}
