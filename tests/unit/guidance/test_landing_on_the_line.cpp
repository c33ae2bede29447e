// docs/specification.md §14: the model (6), (12) integrated numerically (RK4, step 5e-3) under the analytic program
// ends on the line: |z| ≤ 1e-8, heading error (mod 2π) ≤ 1e-9, x within 1e-8 of x_m — then stays there wings level.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "landsim/guidance/program_simulation.hpp"
#include "seed_example.hpp"

using namespace landsim::guidance;

namespace {
constexpr double kStep = 5e-3;  // RK4, normalised time
double heading_error(double psi, double line) { return std::abs(wrapped_heading(psi - line)); }

void expect_lands_on_the_line(const NormalisedProblem& q) {
  const BankProgram b = min_time_program(q);
  ASSERT_TRUE(b.found);
  const auto run = simulate_program(q, b, kStep);
  const LineState& end = run.back().state;
  EXPECT_NEAR(run.back().tau, b.total_time, 1e-9);  // the steps' sum
  EXPECT_NEAR(end.z, 0.0, 1e-8);
  EXPECT_LT(heading_error(end.psi, q.line_heading), 1e-9);
  EXPECT_NEAR(end.x, b.along_displacement, 1e-8);
  // The closed-form end point agrees too.
  EXPECT_NEAR(b.points[b.segment_count].state.z, 0.0, 1e-10);
  // Wings level on ψ_П the aircraft stays on the line (dz/dτ = sin ψ_П + u_z − w_z = 0).
  const auto held = simulate_program(q, b, kStep, 5.0);
  EXPECT_NEAR(held.back().state.z, 0.0, 1e-8);
}
}  // namespace

TEST(LandingOnTheLine, SeedExamples) {
  for (auto [z0, psi0] : {std::pair{-1.0, 100.0}, {1.0, 100.0}, {3.5, -150.0}, {0.0, -150.0}, {-3.0, -150.0},
                          {-5.0, 150.0}}) {
    SCOPED_TRACE(testing::Message() << "z0 = " << z0 << ", psi0 = " << psi0);
    expect_lands_on_the_line(normalise(guidance_test::seed_problem(z0, psi0)));
  }
}

TEST(LandingOnTheLine, RandomStatesAndConditions) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> z(-6, 6), psi(-std::numbers::pi, std::numbers::pi), drift(-0.6, 0.6),
      bank(15, 45);
  for (int i = 0; i < 100; ++i) {
    NormalisedProblem q;
    q.start = {z(rng), psi(rng), 0.0};
    q.model = {drift(rng), drift(rng), std::tan(bank(rng) * std::numbers::pi / 180)};
    q.line_heading = std::asin(-q.model.drift_across);
    SCOPED_TRACE(testing::Message() << "case " << i);
    expect_lands_on_the_line(q);
  }
}

TEST(LandingOnTheLine, AlongLimitPicksTheFastestProgramThatMeetsIt) {
  // Example 2: the fastest program ends at x_m = −1.995, the table's at 3.612; with x_r = −2.5 neither meets (13).
  NormalisedProblem q = normalise(guidance_test::seed_problem(+1, 100));
  const BankProgram free = min_time_program(q);
  q.along_limit = free.along_displacement - 0.5;
  const BankProgram limited = min_time_program(q);
  if (limited.meets_along_limit) {
    EXPECT_LE(limited.along_displacement, q.along_limit);
    EXPECT_GE(limited.total_time, free.total_time);
  } else {
    EXPECT_NEAR(limited.total_time, free.total_time, 1e-12);
  }
  q.along_limit = -1e3;
  EXPECT_FALSE(min_time_program(q).meets_along_limit);
}
