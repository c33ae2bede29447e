// docs/specification.md §14: [S] Table 2 reproduced, misprints corrected (example 2: z0 = +1; example 4: ψ+− = +1.073
// and the structure {+1, −1}; example 6: the region Ω−0−). Our inputs are the seed's unrounded ones (seed_example.hpp);
// the paper computed with rounded ones (V = 89.2 m/s, ψ_П = −9.8°, three-digit normalised factors), and our
// values differ from the printed ones by at most 0.0046: tolerances 0.005 on τ, z, x and 0.001 rad on ψ.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "landsim/guidance/seed_region_table.hpp"
#include "seed_example.hpp"

using namespace landsim::guidance;

namespace {

struct PrintedPoint {
  double tau, z, psi;
};
struct PrintedExample {
  double z0, psi0_deg;
  SeedRegion region;
  const char* structure;
  std::vector<PrintedPoint> switches;  // the switching points, in order
  double tau_m, x_m;
};

const std::vector<PrintedExample>& table2() {
  static const std::vector<PrintedExample> t = {
      {-1, 100, SeedRegion::minus_plus, "{-1, +1}", {{4.097, 0.559, -1.124}}, 5.457, 3.457},
      {+1, 100, SeedRegion::minus_free_plus, "{-1, 0, +1}", {{4.736, 2.048, -1.571}, {5.917, 1.069, -1.571}}, 7.916,
       3.612},
      {3.5, -150, SeedRegion::plus_free_plus, "{+1, 0, +1}", {{1.496, 2.516, -1.571}, {3.238, 1.069, -1.571}}, 5.237,
       0.201},
      {0, -150, SeedRegion::plus_minus, "{+1, -1}", {{5.271, -1.026, 1.073}}, 7.048, 3.104},
      {-3, -150, SeedRegion::plus_free_minus, "{+1, 0, -1}", {{5.982, -3.224, 1.571}, {7.1759, -1.828, 1.571}}, 9.664,
       3.315},
      {-5, 150, SeedRegion::minus_free_minus, "{-1, 0, -1}", {{1.496, -3.510, 1.571}, {2.934, -1.828, 1.571}}, 5.421,
       0.678},
  };
  return t;
}

constexpr double kTimeTol = 0.005, kOffsetTol = 0.005, kHeadingTol = 0.001;

}  // namespace

TEST(Table2, SeedNormalisationFactors) {
  // [S] §3: V = 89.2 m/s, ψ_П = −9.8°, τ = 0.11 t, z = 1.23 Z[km].
  const auto p = guidance_test::seed_problem(0, 0);
  EXPECT_NEAR(p.airspeed, 89.2, 0.05);
  const auto q = normalise(p);
  EXPECT_NEAR(q.line_heading / landsim::units::kDeg, -9.8, 0.05);
  EXPECT_NEAR(p.gravity / p.airspeed, 0.11, 0.0005);
  EXPECT_NEAR(1000 * p.gravity / (p.airspeed * p.airspeed), 1.23, 0.005);
}

TEST(Table2, TheRegionTableProgramsReproduceThePublishedPoints) {
  for (const PrintedExample& e : table2()) {
    SCOPED_TRACE(testing::Message() << "z0 = " << e.z0 << ", psi0 = " << e.psi0_deg << " deg");
    const NormalisedProblem q = normalise(guidance_test::seed_problem(e.z0, e.psi0_deg));
    EXPECT_EQ(seed_region(q), e.region);
    const BankProgram b = seed_program(q);
    ASSERT_TRUE(b.found);
    EXPECT_EQ(b.structure(), e.structure);
    ASSERT_EQ(b.segment_count, static_cast<int>(e.switches.size()) + 1);
    for (std::size_t i = 0; i < e.switches.size(); ++i) {
      const CharacteristicPoint& pt = b.points[i + 1];
      EXPECT_NEAR(pt.tau, e.switches[i].tau, kTimeTol);
      EXPECT_NEAR(pt.state.z, e.switches[i].z, kOffsetTol);
      EXPECT_NEAR(wrapped_heading(pt.state.psi), e.switches[i].psi, kHeadingTol);
    }
    EXPECT_NEAR(b.total_time, e.tau_m, kTimeTol);
    EXPECT_NEAR(b.along_displacement, e.x_m, kOffsetTol);
  }
}

TEST(Table2, TheGlobalMinimumAgreesWithTheTableInExamples1346) {
  for (int i : {0, 2, 3, 5}) {
    const PrintedExample& e = table2()[i];
    const NormalisedProblem q = normalise(guidance_test::seed_problem(e.z0, e.psi0_deg));
    const BankProgram best = min_time_program(q);
    EXPECT_EQ(best.structure(), e.structure) << "example " << i + 1;
    EXPECT_NEAR(best.total_time, seed_program(q).total_time, 1e-12) << "example " << i + 1;
  }
}

TEST(Table2, Example2IsFasterTurningRightThroughTheTail) {
  // ψ0 = 100°: a right turn of 170° onto ψ = −π/2 (through 180°) beats the table's left turn of 190°.
  const NormalisedProblem q = normalise(guidance_test::seed_problem(+1, 100));
  const BankProgram best = min_time_program(q);
  EXPECT_EQ(best.structure(), "{+1, 0, +1}");
  EXPECT_NEAR(best.total_time, 6.7225, 1e-4);
  EXPECT_NEAR(best.along_displacement, -1.9954, 1e-4);
  EXPECT_NEAR(seed_program(q).total_time - best.total_time, 1.198, 1e-3);
}

TEST(Table2, Example5IsFasterWithALongLeftTurn) {
  // ψ0 = −150°, z0 = −3: a short right turn to ψ = −126.6°, then 243° of left turn onto ψ_П − 2π; the table's
  // {+1, 0, −1} turns 240° right first and is 3.01 slower. The switching heading lies outside [S]'s interval
  // (ψ_П, π/2] for ψ+−, which is why the seed does not find it.
  const NormalisedProblem q = normalise(guidance_test::seed_problem(-3, -150));
  const BankProgram best = min_time_program(q);
  EXPECT_EQ(best.structure(), "{+1, -1}");
  EXPECT_NEAR(best.points[1].tau, 0.5841, 1e-4);
  EXPECT_NEAR(best.points[1].state.psi, -2.2090, 1e-4);
  EXPECT_NEAR(best.total_time, 6.6461, 1e-4);
  EXPECT_NEAR(seed_program(q).total_time - best.total_time, 3.013, 1e-3);
}

TEST(SeedRegionTable, NeverFasterThanTheGlobalProgramAndOftenSlower) {
  // The seed's phase plane (Fig. 2): z0 ∈ [−6, 6], ψ0 ∈ (−π, π], a 121 × 120 grid.
  int states = 0, slower = 0, unsolved = 0;
  double worst = 0;
  for (int i = 0; i <= 120; ++i)
    for (int j = 0; j < 120; ++j) {
      const double z0 = -6 + 0.1 * i, psi0 = -180 + 3 * j + 1.5;
      const NormalisedProblem q = normalise(guidance_test::seed_problem(z0, psi0));
      const BankProgram best = min_time_program(q), seed = seed_program(q);
      ++states;
      if (!seed.found) { ++unsolved; continue; }
      EXPECT_LE(best.total_time, seed.total_time + 1e-9) << z0 << " " << psi0;
      if (seed.total_time > best.total_time + 1e-6) ++slower, worst = std::max(worst, seed.total_time - best.total_time);
    }
  std::cout << "Table 1 over the seed's phase plane: " << slower << "/" << states << " states slower than the global "
            << "program (worst by " << worst << "), " << unsolved << " with no table program\n";
  EXPECT_GT(slower, 0);
}
