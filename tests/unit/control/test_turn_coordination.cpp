// Issue 17, turn coordination (turn_coordination.hpp): the lateral loop the autopilot closes at landing flaps and
// 140 kt — the [R] static roll loop on the aileron, the washed-out yaw damper and the sideslip feedback k_β on the
// rudder — linearized about the trim: it is Hurwitz with the margins of [H], and its Dutch roll stays inside
// MIL-F-8785C's Level 1 minimums for a Class III airplane in Category C (ζ ≥ 0.08, ζωn ≥ 0.10 1/s, ωn ≥ 0.4 rad/s)
// at the k_β that the localizer captures need (docs/autopilot-design.md, "The roll-in at landing flaps").
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <complex>
#include <cstdio>
#include <initializer_list>

#include "airframe/b747_fixture.hpp"
#include "landsim/airframe/trim.hpp"
#include "landsim/control/aircraft_design.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/control/turn_coordination.hpp"
#include "landsim/core/units.hpp"
#include "landsim/stability/hurwitz.hpp"

using namespace landsim;

namespace {

// Lateral states Vz1, ωx1, ωy1, γ and the yaw damper's washout state; ψ, Z are neutral in still air.
using LateralLoop = Eigen::Matrix<double, 5, 5>;

LateralLoop lateral_loop(double k_sideslip) {
  const auto& ac = b747();
  const auto& cfg = ac.configuration("landing_flaps30");
  airframe::TrimRequest req;
  req.airspeed = 140 * units::kKnot;
  req.height = 300;
  const airframe::TrimResult t = airframe::trim(ac, cfg, req);
  const control::AutopilotDesign d = control::design_autopilot(airframe::jacobians(t.x, t.u, req.environment, ac, cfg), t.x);
  const control::HoldGains holds;
  const auto rate = [&](const Eigen::Matrix<double, 5, 1>& z) {
    State x = t.x;
    x[kVz] += z[0], x[kWx] += z[1], x[kWy] += z[2], x[kGamma] += z[3];
    Controls u = t.u;
    const double beta = airframe::evaluate<double>(x, u, req.environment, ac, cfg).beta;
    u[kAileron] += -d.roll_static.k_dgamma * z[3] - d.roll_static.k_gammadot * z[1];  // [R] (2), γзад = 0
    const double washed = z[2] - z[4];
    u[kRudder] = control::coordinated_rudder(t.u[kRudder] - holds.k_yaw_damper * washed, beta - t.beta, t.u[kRudder],
                                             k_sideslip);
    const State xdot = airframe::evaluate<double>(x, u, req.environment, ac, cfg).xdot;
    Eigen::Matrix<double, 5, 1> r;
    r << xdot[kVz], xdot[kWx], xdot[kWy], xdot[kGamma], washed / holds.yaw_washout;
    return r;
  };
  LateralLoop a;
  for (int j = 0; j < 5; ++j) {
    Eigen::Matrix<double, 5, 1> e = Eigen::Matrix<double, 5, 1>::Zero();
    e[j] = 1e-6;
    a.col(j) = (rate(e) - rate(-e)) / 2e-6;
  }
  return a;
}

struct DutchRoll {
  double natural_frequency, damping;
};

DutchRoll dutch_roll(const LateralLoop& a) {
  const Eigen::EigenSolver<LateralLoop> es(a);
  DutchRoll best{0, 0};
  for (const std::complex<double> l : es.eigenvalues())
    if (l.imag() > 1e-6 && std::abs(l) > best.natural_frequency) best = {std::abs(l), -l.real() / std::abs(l)};
  return best;
}

stability::Polynomial characteristic_polynomial(const LateralLoop& a) {
  const Eigen::EigenSolver<LateralLoop> es(a);
  Eigen::VectorXcd c = Eigen::VectorXcd::Ones(1);  // ascending coefficients of Π(p − λ)
  for (const std::complex<double> l : es.eigenvalues()) {
    Eigen::VectorXcd n = Eigen::VectorXcd::Zero(c.size() + 1);
    n.tail(c.size()) += c;
    n.head(c.size()) -= l * c;
    c = n;
  }
  std::vector<double> ascending(c.size());
  for (int i = 0; i < c.size(); ++i) ascending[i] = c[i].real();
  return stability::Polynomial(ascending);
}

}  // namespace

TEST(TurnCoordination, TheLateralLoopKeepsALevelOneDutchRollAtTheCapturesSideslipGain) {
  for (double k : {0.0, 2.0, control::kTurnCoordination}) {
    const LateralLoop a = lateral_loop(k);
    const DutchRoll dr = dutch_roll(a);
    const stability::Polynomial p = characteristic_polynomial(a);
    double worst_margin = 0;
    for (double mu : stability::stability_margins(p)) worst_margin = std::max(worst_margin, mu);
    std::printf("k_beta %4.1f: Dutch roll wn %.2f rad/s, zeta %.2f, zeta wn %.2f 1/s; Hurwitz %d, largest mu %.3f\n", k,
                dr.natural_frequency, dr.damping, dr.damping * dr.natural_frequency, stability::is_hurwitz(p),
                worst_margin);
    EXPECT_TRUE(stability::is_hurwitz(p)) << k;
    EXPECT_LT(worst_margin, 1.0) << k;  // [H] (4.5), necessary
    EXPECT_GE(dr.damping, 0.08) << k;
    EXPECT_GE(dr.damping * dr.natural_frequency, 0.10) << k;
    EXPECT_GE(dr.natural_frequency, 0.4) << k;
  }
}
