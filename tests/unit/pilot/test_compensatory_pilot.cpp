// docs/specification.md §9 ([A] §3): T_D·dΔδ/dt + Δδ = K·[T1·dΔh(t − τ)/dt + Δh(t − τ)], ZOH-discretised.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "landsim/pilot/compensatory_pilot.hpp"

using landsim::pilot::CompensatoryParameters;
using landsim::pilot::CompensatoryPilot;

namespace {
const CompensatoryParameters kSets[] = {
    {2.0, 0.2, 0.2, 0.01}, {0.1, 0.01, 0.0, 0.5}, {5.0, 0.5, 0.35, 0.005}, {0.15, 0.45, 0.1, 1.0}, {1.0, 0.0, 0.05, -2.0}};
}

TEST(CompensatoryPilot, StepResponseIsTheContinuousSolutionAtEveryFrame) {
  // Δh = 1 m from t = 0: Δδ(t) = K·[1 − (1 − T1/T_D)·exp(−(t − τ)/T_D)] for t ≥ τ, 0 before.
  const double dt = 0.01;
  for (const auto& p : kSets) {
    CompensatoryPilot pilot(p, dt);
    for (int k = 0; k < 2000; ++k) {
      const double t = k * dt, y = pilot.step(1.0);
      const double exact = t + 1e-12 < p.tau ? 0.0 : p.gain * (1.0 - (1.0 - p.t1 / p.td) * std::exp(-(t - p.tau) / p.td));
      ASSERT_NEAR(y, exact, 1e-12 * std::abs(p.gain)) << "T_D " << p.td << " t " << t;
    }
  }
}

TEST(CompensatoryPilot, SineResponseHasTheModelsGainAndPhase) {
  // The ZOH discretisation of a smooth input: |W(jω)| and arg W(jω) = atan(ωT1) − atan(ωT_D) − ωτ, to O(ω·dt).
  const double dt = 0.01;
  const CompensatoryParameters p{2.0, 0.2, 0.25, 0.01};
  for (double w : {0.3, 1.0, 3.0}) {
    CompensatoryPilot pilot(p, dt);
    const std::complex<double> jw(0.0, w);
    const std::complex<double> gain = p.gain * (1.0 + jw * p.t1) / (1.0 + jw * p.td) * std::exp(-jw * p.tau);
    double worst = 0.0;
    for (int k = 0; k < 40000; ++k) {
      const double t = k * dt, y = pilot.step(std::sin(w * t));
      if (t > 10.0 * p.td) worst = std::max(worst, std::abs(y - std::abs(gain) * std::sin(w * t + std::arg(gain))));
    }
    EXPECT_LT(worst, std::abs(gain) * w * dt) << "ω " << w;
  }
}

TEST(CompensatoryPilot, ResetIsBumpless) {
  const double dt = 0.01;
  CompensatoryPilot pilot({2.0, 0.2, 0.2, 0.01}, dt);
  pilot.reset(0.05, 2.0);  // the current elevator increment, the current deviation
  EXPECT_EQ(pilot.output(), 0.05);
  EXPECT_NEAR(pilot.step(2.0), 0.05, 1e-15);
  // From there the output relaxes to K·Δh = 0.02 with T_D: monotone, no frame-to-frame jump.
  double last = 0.05;
  for (int k = 1; k < 3000; ++k) {
    const double y = pilot.step(2.0);
    EXPECT_LE(y, last + 1e-15);
    EXPECT_LT(last - y, (0.05 - 0.02) * dt / 2.0 + 1e-15);
    last = y;
  }
  EXPECT_NEAR(last, 0.02, 1e-7);
}

TEST(CompensatoryPilot, AlignKeepsTheHistoryAndIsBumpless) {
  const double dt = 0.01;
  const CompensatoryParameters p{1.0, 0.3, 0.2, 0.02};
  CompensatoryPilot pilot(p, dt);
  const auto h = [](double t) { return 5.0 * std::sin(0.5 * t); };
  int k = 0;
  for (; k < 1000; ++k) pilot.step(h(k * dt));
  pilot.align(-0.03);  // the elevator increment the autopilot left
  const double next = pilot.step(h(k * dt));
  // The change is K·T1/T_D times the change of the delayed deviation over one frame (|dh/dt| ≤ 2.5 m/s).
  EXPECT_NEAR(next, -0.03, p.gain * p.t1 / p.td * 2.5 * dt);
  EXPECT_NE(next, -0.03);
}

TEST(CompensatoryPilot, RejectsAnIllPosedModel) {
  const auto message = [](const CompensatoryParameters& p) {
    try {
      CompensatoryPilot(p, 0.01);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({0.0, 0.2, 0.2, 0.01}).find("T_D"), std::string::npos);
  EXPECT_NE(message({1.0, -0.1, 0.2, 0.01}).find("T1"), std::string::npos);
  EXPECT_NE(message({1.0, 0.2, -0.2, 0.01}).find("τ"), std::string::npos);
  EXPECT_NE(message({1.0, 0.2, 0.2, NAN}).find("K"), std::string::npos);
  EXPECT_THROW(CompensatoryPilot({1.0, 0.2, 0.2, 0.01}, 0.0), std::invalid_argument);
}
