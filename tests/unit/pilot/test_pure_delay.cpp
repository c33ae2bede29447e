// docs/specification.md §9: the pilot's reaction delay τ on the frame step.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "landsim/pilot/pure_delay.hpp"

using landsim::pilot::PureDelay;

TEST(PureDelay, ExactForMultiplesOfTheFrameStep) {
  std::mt19937 rng(7);
  std::normal_distribution<double> u(0.0, 1.0);
  for (double tau : {0.0, 0.01, 0.2, 0.35, 1.0}) {
    PureDelay d(tau, 0.01, 0.0);
    const int m = static_cast<int>(std::lround(tau / 0.01));
    std::vector<double> in;
    for (int k = 0; k < 500; ++k) {
      in.push_back(u(rng));
      const double out = d.step(in.back());
      EXPECT_EQ(out, k >= m ? in[static_cast<std::size_t>(k - m)] : 0.0) << "τ " << tau << " k " << k;
    }
  }
}

TEST(PureDelay, InterpolatesLinearlyBetweenFrames) {
  // A ramp u = 3·t is linear over every frame, so the interpolated delay is exact: u(t − τ) = 3·(t − τ).
  const double dt = 0.02;
  for (double tau : {0.005, 0.237, 0.61}) {
    PureDelay d(tau, dt, 0.0);
    for (int k = 0; k < 200; ++k) {
      const double t = k * dt;
      const double out = d.step(3.0 * t);
      if (t > tau + dt) {
        EXPECT_NEAR(out, 3.0 * (t - tau), 1e-12) << "τ " << tau << " t " << t;
      }
    }
  }
}

TEST(PureDelay, StartsFromASteadyHistoryAndRefills) {
  PureDelay d(0.1, 0.01, 4.0);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(d.step(1.0), 4.0);
  EXPECT_EQ(d.step(1.0), 1.0);
  d.fill(-2.0);
  EXPECT_EQ(d.step(0.0), -2.0);
}

TEST(PureDelay, RejectsANegativeDelayOrFrameStep) {
  EXPECT_THROW(PureDelay(-0.1, 0.01), std::invalid_argument);
  EXPECT_THROW(PureDelay(0.1, 0.0), std::invalid_argument);
}
