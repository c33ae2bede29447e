// The equations of [A] §2 with the corrections of docs/specification.md §1, the gyroscopic switch, sign conventions,
// touchdown.
#include <gtest/gtest.h>

#include "airframe/b747_fixture.hpp"
#include "landsim/airframe/dynamics.hpp"
#include "landsim/airframe/touchdown.hpp"
#include "landsim/airframe/trim.hpp"

using namespace landsim;
using namespace landsim::airframe;

namespace {

// Faster rates than manoeuvring_state(), so that the gyroscopic terms are large.
State rotating_state() {
  State x = manoeuvring_state();
  x.segment<3>(kWx) << 0.10, -0.06, 0.04;
  return x;
}

Controls some_controls() {
  Controls u;
  u << 0.35, 0.02, 0.01, -0.03;
  return u;
}

TEST(Equations, WithoutGyroscopicTermsTheMomentEquationsAreThePrintedOnes) {
  const auto& ac = b747();
  const auto& cfg = ac.configuration("approach_flaps20");
  ModelOptions printed;
  printed.gyroscopic = false;
  const auto e = evaluate<double>(rotating_state(), some_controls(), {}, ac, cfg, printed);
  const Eigen::Vector3d m = e.moment_body;
  const double det = ac.ix * ac.iy - ac.ixy * ac.ixy;
  EXPECT_DOUBLE_EQ(e.xdot[kWx], (ac.iy * m.x() + ac.ixy * m.y()) / det);
  EXPECT_DOUBLE_EQ(e.xdot[kWy], (ac.ixy * m.x() + ac.ix * m.y()) / det);
  EXPECT_DOUBLE_EQ(e.xdot[kWz], m.z() / ac.iz);
}

TEST(Equations, GyroscopicTermsAreTheFullEulerEquations) {
  const auto& ac = b747();
  const auto& cfg = ac.configuration("approach_flaps20");
  const State x = rotating_state();
  const auto e = evaluate<double>(x, some_controls(), {}, ac, cfg);
  Eigen::Matrix3d inertia;
  inertia << ac.ix, -ac.ixy, 0, -ac.ixy, ac.iy, 0, 0, 0, ac.iz;
  const Eigen::Vector3d w = x.segment<3>(kWx), wdot = e.xdot.segment<3>(kWx);
  // I·ω̇ + ω×(I·ω) = M
  EXPECT_LT((inertia * wdot + w.cross(inertia * w) - e.moment_body).norm(), 1e-9 * e.moment_body.norm());
  // … and they matter at these rates.
  ModelOptions printed;
  printed.gyroscopic = false;
  const auto p = evaluate<double>(x, some_controls(), {}, ac, cfg, printed);
  EXPECT_GT((p.xdot.segment<3>(kWx) - wdot).norm(), 1e-5);
}

TEST(Equations, TranslationalEquationsWithTheCorrectedSigns) {
  // V̇ = F/m − ω×V + Rᵀ·(0, −g, 0): in particular V̇z1 = Z1/m − ωx1·Vy1 + ωy1·Vx1 + g·cosϑ·sinγ (docs/specification.md
  // §1).
  const auto& ac = b747();
  const State x = rotating_state();
  const auto e = evaluate<double>(x, some_controls(), {}, ac, ac.configuration("approach_flaps20"));
  const Eigen::Vector3d v = x.head<3>(), w = x.segment<3>(kWx);
  const Eigen::Matrix3d r = body_to_earth(x[kPsi], x[kTheta], x[kGamma]);
  const Eigen::Vector3d expected = e.force_body / ac.mass - w.cross(v) + r.transpose() * Eigen::Vector3d(0, -kGravity, 0);
  EXPECT_LT((e.xdot.head<3>() - expected).norm(), 1e-12);
  EXPECT_NEAR(e.xdot[kVz], e.force_body.z() / ac.mass - w.x() * v.y() + w.y() * v.x() +
                               kGravity * std::cos(x[kTheta]) * std::sin(x[kGamma]), 1e-12);
}

TEST(Equations, ThrustActsAlongTheThrustLine) {
  // P·cos φp in V̇x1 and P·sin φp in V̇y1 (the printed cos φp in V̇y1 is a misprint).
  // Without the lift's α̇ term, which would feed the thrust's own V̇y back into the lift.
  const auto& ac = b747();
  Configuration cfg = ac.configuration("approach_flaps20");
  cfg.coefficients.cy_alpha_dot = 0;
  const State x = rotating_state();
  Controls u = some_controls();
  const auto a = evaluate<double>(x, u, {}, ac, cfg);
  u[kThrottle] += 0.1;
  const auto b = evaluate<double>(x, u, {}, ac, cfg);
  const double dp = b.thrust - a.thrust;
  EXPECT_NEAR(b.xdot[kVx] - a.xdot[kVx], dp * std::cos(ac.thrust_angle) / ac.mass, 1e-12);
  EXPECT_NEAR(b.xdot[kVy] - a.xdot[kVy], dp * std::sin(ac.thrust_angle) / ac.mass, 1e-12);
  EXPECT_NEAR(dp, 0.1 * ac.thrust_max * std::pow(a.density / kSeaLevelDensity, 0.75), 1e-6);
}

TEST(Equations, ControlSignConventions) {
  // docs/conventions.md: +δB (trailing edge down) pitches the nose down, +δэ rolls the right wing down,
  // +δH (trailing edge left) yaws the nose left.
  const auto& ac = b747();
  const auto& cfg = ac.configuration("approach_flaps20");
  TrimRequest req;
  req.airspeed = 85;
  const TrimResult t = trim(ac, cfg, req);
  const auto response = [&](int control) {
    Controls u = t.u;
    u[control] += 0.02;
    return (derivative<double>(t.x, u, {}, ac, cfg) - derivative<double>(t.x, t.u, {}, ac, cfg)).eval();
  };
  EXPECT_LT(response(kElevator)[kWz], 0.0);
  EXPECT_GT(response(kAileron)[kWx], 0.0);
  EXPECT_GT(response(kRudder)[kWy], 0.0);
  EXPECT_GT(response(kThrottle)[kVx], 0.0);
}

TEST(Equations, NoWindMeansAirAndGroundVelocityCoincide) {
  const auto& ac = b747();
  const State x = rotating_state();
  const auto e = evaluate<double>(x, some_controls(), {}, ac, ac.configuration("approach_flaps20"));
  EXPECT_NEAR(e.airspeed, x.head<3>().norm(), 1e-12);
  EXPECT_NEAR(e.alpha, -std::atan(x[kVy] / x[kVx]), 1e-12);
  EXPECT_NEAR(e.beta, std::asin(x[kVz] / x.head<3>().norm()), 1e-12);
}

TEST(Equations, AHeadwindRaisesTheAirspeed) {
  const auto& ac = b747();
  State x = rotating_state();
  x[kPsi] = x[kTheta] = x[kGamma] = 0;
  Environment env;
  env.wind = {-10, 0, 0};  // blowing towards −Xg: a headwind for an aircraft flying along +Xg
  const auto e = evaluate<double>(x, some_controls(), env, ac, ac.configuration("approach_flaps20"));
  EXPECT_NEAR(e.airspeed, (x.head<3>() + Eigen::Vector3d(10, 0, 0)).norm(), 1e-12);
}

TEST(Touchdown, MainGearHeightFollowsTheAttitude) {
  const auto& ac = b747();
  State x = State::Zero();
  x[kYg] = 10.0;
  EXPECT_NEAR(main_gear_height(x, ac), 10.0 + ac.main_gear.y(), 1e-12);
  x[kTheta] = 0.1;  // nose up: the gear aft of the CG goes down
  EXPECT_NEAR(main_gear_height(x, ac), 10.0 + ac.main_gear.x() * std::sin(0.1) + ac.main_gear.y() * std::cos(0.1),
              1e-12);
  x[kTheta] = 0.0;
  x[kGamma] = 0.1;  // right wing down: the right gear is the lower one
  EXPECT_NEAR(main_gear_height(x, ac),
              10.0 + ac.main_gear.y() * std::cos(0.1) - ac.main_gear.z() * std::sin(0.1), 1e-12);
}

}  // namespace
