// Trim at the published flight conditions (docs/specification.md §1 validation): α, CL, CD within 2 % of NASA CR-2144.
#include <gtest/gtest.h>

#include "airframe/b747_fixture.hpp"
#include "airframe/published_b747.hpp"
#include "landsim/airframe/trim.hpp"

using namespace landsim;
using namespace landsim::airframe;

namespace {

struct Case {
  const char* config;
  const published::Condition* data;
  double alpha_tolerance;  // docs/validation-airframe.md: the thrust line's share of the lift
};

TrimResult trim_at(const Case& c, bool thrust_along_flight_path) {
  Aircraft ac = b747();
  // CR-2144 trims with lift = weight, i.e. thrust along the flight path; our physical thrust line is at
  // φp = −2.5° to the fuselage, so its normal component carries a little of the weight.
  if (thrust_along_flight_path) ac.thrust_angle = -c.data->alpha;
  TrimRequest req;
  req.airspeed = c.data->mach_speed;
  req.height = 0;
  return trim(ac, ac.configuration(c.config), req);
}

class PublishedTrim : public ::testing::TestWithParam<Case> {};

TEST_P(PublishedTrim, ReproducesAlphaLiftAndDragWithinTwoPercent) {
  const auto& c = *GetParam().data;
  const TrimResult t = trim_at(GetParam(), false);
  EXPECT_NEAR(t.alpha / c.alpha, 1.0, GetParam().alpha_tolerance) << "alpha " << t.alpha / units::kDeg << " deg";
  EXPECT_NEAR(t.lift_coefficient / c.cl, 1.0, 0.02) << "CL " << t.lift_coefficient;
  EXPECT_NEAR(t.drag_coefficient / c.cd, 1.0, 0.02) << "CD " << t.drag_coefficient;
  EXPECT_LT(t.residual, 1e-9);
  EXPECT_NEAR(t.beta, 0.0, 1e-9);
  EXPECT_NEAR(t.u[kRudder], 0.0, 1e-9);
  EXPECT_NEAR(t.u[kAileron], 0.0, 1e-9);
}

TEST_P(PublishedTrim, WithTheDataSetsOwnThrustAssumptionTheResidualIsThePrintedRounding) {
  // CL is printed to three digits: ±0.005 in CL is ±0.6 % in α at condition 1 (W/qS = 1.767 against 1.76).
  const auto& c = *GetParam().data;
  const TrimResult t = trim_at(GetParam(), true);
  EXPECT_NEAR(t.alpha / c.alpha, 1.0, 0.01) << "alpha " << t.alpha / units::kDeg << " deg";
  EXPECT_NEAR(t.lift_coefficient / c.cl, 1.0, 0.005) << "CL " << t.lift_coefficient;
  EXPECT_NEAR(t.drag_coefficient / c.cd, 1.0, 0.005) << "CD " << t.drag_coefficient;
}

// Condition 2 (the approach) meets the 2 % of docs/specification.md §1 on α too; condition 1 (landing: CD 0.263, so 2.6
// times the thrust) misses it by the thrust's normal component, 2.5 %: shown here, explained in the docs.
INSTANTIATE_TEST_SUITE_P(B747, PublishedTrim,
                         ::testing::Values(Case{"approach_flaps20", &published::kCondition2, 0.02},
                                           Case{"landing_flaps30", &published::kCondition1, 0.03}),
                         [](const auto& param_info) { return std::string(param_info.param.config); });

TEST(Trim, LevelFlightBalancesWeightWithLiftAndTheThrustComponent) {
  // Perpendicular to the velocity in level flight: W = L + P·sin(αφ + φp), to rounding.
  const auto& ac = b747();
  const auto& cfg = ac.configuration("approach_flaps20");
  TrimRequest req;
  req.airspeed = 85.0;
  const TrimResult t = trim(ac, cfg, req);
  const auto e = evaluate<double>(t.x, t.u, req.environment, ac, cfg);
  const double lift = t.lift_coefficient * e.dynamic_pressure * ac.wing_area;
  const double normal_thrust = e.thrust * std::sin(e.alpha_fuselage + ac.thrust_angle);
  EXPECT_NEAR((lift + normal_thrust) / (ac.mass * kGravity), 1.0, 1e-9);
}

TEST(Trim, SteadyDescentOnTheGlideslope) {
  const auto& ac = b747();
  TrimRequest req;
  req.airspeed = 80.0;
  req.flight_path = -3.0 * units::kDeg;
  req.height = 300;
  const TrimResult t = trim(ac, ac.configuration("landing_flaps30"), req);
  const Eigen::Vector3d v = body_to_earth(t.x[kPsi], t.x[kTheta], t.x[kGamma]) * t.x.head<3>();
  EXPECT_NEAR(std::asin(v.y() / v.norm()), -3.0 * units::kDeg, 1e-10);
  const State xdot = derivative<double>(t.x, t.u, req.environment, ac, ac.configuration("landing_flaps30"));
  EXPECT_LT(xdot.head<6>().cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Trim, CrabsIntoACrosswindToHoldTheTrack) {
  // 10 m/s from the right (blowing towards −Zg); the ground track stays on the runway axis.
  const auto& ac = b747();
  TrimRequest req;
  req.airspeed = 80.0;
  req.height = 300;
  req.track = 0.0;
  req.environment.wind = {0, 0, -10};
  const TrimResult t = trim(ac, ac.configuration("approach_flaps20"), req);
  // Nose into the wind (to the right, negative ψ): sin(crab) = 10/80, wings level, no sideslip.
  EXPECT_NEAR(t.x[kPsi], -std::asin(10.0 / 80.0), 1e-9);
  EXPECT_NEAR(t.beta, 0.0, 1e-9);
  const Eigen::Vector3d v = body_to_earth(t.x[kPsi], t.x[kTheta], t.x[kGamma]) * t.x.head<3>();
  EXPECT_NEAR(v.z(), 0.0, 1e-9);
}

TEST(Trim, RefusesAClimbBeyondFullThrottle) {
  TrimRequest req;
  req.airspeed = 80.0;
  req.flight_path = 15 * units::kDeg;
  EXPECT_THROW(trim(b747(), b747().configuration("landing_flaps30"), req), std::runtime_error);
}

}  // namespace
