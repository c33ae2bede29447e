// docs/specification.md §12, identifiability.hpp: the Cramér–Rao bound on the pilot's weights from one record. On a
// short capture from H1 (10 s, 3 intervals): the bound is proportional to the sensor noise, knowing the start exactly
// can only tighten it (the information of a subset of parameters), and the fixed weight carries none. The H1 figures at
// sensor grade are bench_optim's BM_PilotWeightsCramerRao (docs/optimization.md, "What the data can identify").
#include <gtest/gtest.h>

#include <cstdio>

#include "landsim/optim/identifiability.hpp"
#include "optim/h1_fixture.hpp"

using namespace landsim;
using namespace landsim::optim;

TEST(Identifiability, TheBoundFollowsTheNoiseAndAKnownStartOnlyTightensIt) {
  CaptureProblem p = optim_test::h1_problem(10.0, 3);
  p.criterion.k = CriterionWeights::seed_with_load_penalty();
  GradientOptions o;
  o.metric_update = Metric::kQuasiNewton;
  o.max_iterations = 300;
  const GradientResult pilot = minimize_capture(p, p.grid.constant(p.criterion.trim), o);
  ASSERT_EQ(pilot.status, GradientStatus::kConverged);
  const SensorNoise grade = optim_test::sensor_grade();
  SensorNoise doubled = grade;
  doubled.state *= 2.0;
  doubled.controls *= 2.0;
  const WeightBound b = cramer_rao_bound(p, pilot.theta, o, grade, 100);
  const WeightBound b2 = cramer_rao_bound(p, pilot.theta, o, doubled, 100, 4, 1e-2, 5.0);  // the same start steps
  EXPECT_EQ(b.solves, 2 * (6 + 12));
  for (int i = 0; i < 7; ++i) {
    std::printf("k%d: sigma(ln k) >= %.3g (start known %.3g); twice the noise %.3g\n", i + 1, b.relative_std[i],
                b.relative_std_start_known[i], b2.relative_std[i]);
    if (i == 4) {
      EXPECT_EQ(b.relative_std[i], 0.0);  // the normalisation
      continue;
    }
    EXPECT_GT(b.relative_std[i], 0.0);
    EXPECT_LE(b.relative_std_start_known[i], b.relative_std[i] * (1 + 1e-9));
    EXPECT_NEAR(b2.relative_std[i], 2.0 * b.relative_std[i], 1e-9 * b.relative_std[i]);  // the same solves
  }
  SensorNoise silent = grade;
  silent.controls[kThrottle] = 0.0;
  EXPECT_THROW(cramer_rao_bound(p, pilot.theta, o, silent, 100), std::invalid_argument);
}
