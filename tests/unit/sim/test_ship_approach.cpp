// docs/specification.md §14: the scenario's vehicles flown onto the moving ship's final-approach line by the
// minimum-time bank program (deploy/scenarios/ship_approach.yaml, in-process): each ends on the line with the line's
// heading.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "landsim/control/ship_line_guidance.hpp"
#include "landsim/core/rotation.hpp"
#include "landsim/sim/runner.hpp"

using namespace landsim;

TEST(ShipApproach, EveryVehicleEndsOnTheMovingLine) {
  const sim::Scenario s =
      sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/ship_approach.yaml");
  std::map<int, double> on_line_since;  // vehicle → the time from which |Z| < 15 m and |Δψ| < 2° held
  std::map<int, control::LineRelativeState> last;
  sim::run_in_process(s, [&](const sim::Sample& x) {
    const auto e_ground = x.x;  // position; the ground velocity from the body velocity below
    const Eigen::Matrix3d r = body_to_earth(x.x[kPsi], x.x[kTheta], x.x[kGamma]);
    const Eigen::Vector3d v = r * x.x.head<3>();
    const auto rel = control::relative_to_line({{e_ground[kXg], e_ground[kZg]}, {v.x(), v.z()}},
                                               ship::ship_state(*s.ship, x.t), {x.air.wind.x(), x.air.wind.z()});
    const double heading_error = std::remainder(rel.heading - rel.line_heading, 2 * M_PI);
    const bool on = std::abs(rel.lateral) < 15.0 && std::abs(heading_error) < 2 * units::kDeg;
    if (!on) on_line_since.erase(x.vehicle);
    else if (!on_line_since.count(x.vehicle)) on_line_since[x.vehicle] = x.t;
    last[x.vehicle] = rel;
  });
  for (const auto& v : s.vehicles) {
    const auto& rel = last.at(v.id);
    const double heading_error = std::remainder(rel.heading - rel.line_heading, 2 * M_PI);
    ASSERT_TRUE(on_line_since.count(v.id)) << v.name;
    std::printf("%-26s on the line from t = %.1f s; at the end Z %.2f m, heading error %.3f deg\n", v.name.c_str(),
                on_line_since.at(v.id), rel.lateral, heading_error / units::kDeg);
    EXPECT_LT(std::abs(rel.lateral), 2.0) << v.name;
    EXPECT_LT(std::abs(heading_error), 0.5 * units::kDeg) << v.name;
    EXPECT_LT(on_line_since.at(v.id), 120.0) << v.name;
  }
}
