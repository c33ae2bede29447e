// docs/specification.md §12: the pilot's criterion identified back from a synthetic pilot (the §11 solution from H1
// with the seed's weights) by criterion (8) and Rosenbrock's method, within 1 % from clean data, within 20 % from a
// record with a tenth of sensor-grade noise.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "landsim/optim/gradient_method.hpp"
#include "landsim/optim/inverse.hpp"
#include "optim/h1_fixture.hpp"

using namespace landsim;
using namespace landsim::optim;

namespace {

TEST(InverseProblem, RosenbrockRecoversTheSyntheticPilotsWeightsWithinOnePercent) {
  // One test, so that the synthetic pilot (≈ 30 s) is solved once per process (ctest runs each test alone).
  const optim_test::SolvedCapture pilot = optim_test::solve_h1_capture(true);
  std::cout << "  synthetic pilot: " << pilot.result.history.size() - 1 << " iterations, " << pilot.seconds
            << " s, first-order residual "
            << pilot.result.history.back().stationarity / pilot.result.history.front().stationarity << " of its start\n";
  const InverseProblem record = optim_test::record_of(pilot.problem, pilot.result.theta, 600);

  // The synthetic pilot's own criterion makes I vanish.
  const PilotResiduals res = pilot_residuals(record);
  CriterionParameters exact, other;
  exact << pilot.problem.criterion.k.vector(), pilot.result.nu;
  other = exact;
  other[4] *= 1.1;  // k5 10 % off
  std::cout << "  I(true k, ν) = " << res.objective(exact) << ", I(k5 + 10 %) = " << res.objective(other) << "\n";
  EXPECT_LT(res.objective(exact), 1e-3 * res.objective(other));
  // The least-squares ν for the true k is the direct problem's multiplier.
  const ConstraintVector nu = res.best_multipliers(pilot.problem.criterion.k);
  EXPECT_LT((nu - pilot.result.nu).norm(), 1e-3 * pilot.result.nu.norm());

  // Rosenbrock from a wrong guess.
  const CriterionWeights truth = pilot.problem.criterion.k;
  const Identification id = identify_pilot_criterion(record, optim_test::wrong_guess(truth));
  std::cout << "  I " << id.objective0 << " → " << id.objective << " in " << id.search.evaluations
            << " evaluations; k/k_true = " << id.k.vector().cwiseQuotient(truth.vector()).transpose() << "\n";
  EXPECT_EQ(id.k.k4, 1.0);
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(id.k.vector()[i] / truth.vector()[i], 1.0, 0.01) << "k" << i + 1;
  EXPECT_LT((id.nu - pilot.result.nu).norm(), 0.01 * pilot.result.nu.norm());

  // [A] Fig. 3's experiment: the identified criterion, applied from a second start H2, reproduces the synthetic
  // pilot's capture from there. The seed prints no H2: ours is H1 mirrored about the runway's vertical plane, 2 km
  // nearer and 262 m lower (as bench_optim's BM_IdentifyThenFlyFromH2).
  State h2 = optim_test::h1();
  for (int i : {kVz, kWx, kWy, kPsi, kGamma, kZg}) h2[i] = -h2[i];
  h2[kXg] = -10000.0;
  h2[kYg] = 600.0;
  std::vector<CaptureSample> from_h2[2];
  for (int which = 0; which < 2; ++which) {
    CaptureProblem p = pilot.problem;
    p.x0 = h2;
    p.criterion.k = which == 0 ? truth : id.k;
    GradientOptions o;
    o.metric_update = Metric::kQuasiNewton;
    o.max_iterations = 300;
    from_h2[which] = simulate_capture(p, minimize_capture(p, p.grid.constant(p.criterion.trim), o).theta, 300);
  }
  double h2_difference = 0;
  for (size_t i = 0; i < from_h2[0].size(); ++i)
    h2_difference = std::max(h2_difference, (from_h2[0][i].x.segment<3>(kXg) - from_h2[1][i].x.segment<3>(kXg)).norm());
  std::cout << "  from H2: the identified and the true criterion's captures differ by at most " << h2_difference
            << " m\n";
  EXPECT_LT(h2_difference, 1.0);

  // Noisy record (seeded): controls 1e-4; states at a tenth of sensor grade — 0.005 m/s, 1e-5 rad/s, 1e-5 rad,
  // 5 cm (at full sensor grade the identification fails, docs/optimization.md). The throttle hardly moves
  // (|δT − δT0| ≤ 1e-3), so k4 = 1 cannot hold the scale against the noise: normalised on the elevator's k5.
  InverseProblem noisy = record;
  std::mt19937 rng(20261214);
  std::normal_distribution<double> n01;
  State sx;
  sx << 0.005, 0.005, 0.005, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5, 0.05, 0.05, 0.05;
  for (size_t i = 0; i < noisy.record.t.size(); ++i) {
    for (int j = 0; j < kStateSize; ++j) noisy.record.x[i][j] += sx[j] * n01(rng);
    for (int j = 0; j < kControlSize; ++j) noisy.record.u[i][j] += 1e-4 * n01(rng);
  }
  CriterionWeights guess = optim_test::wrong_guess(truth);
  guess.k4 = 0.8;       // free
  guess.k5 = truth.k5;  // the normalisation
  const Identification noisy_id = identify_pilot_criterion(noisy, guess, {}, 4);
  const Eigen::Matrix<double, 7, 1> ratio = noisy_id.k.vector().cwiseQuotient(truth.vector());
  std::cout << "  noisy (k5 fixed): I " << noisy_id.objective0 << " → " << noisy_id.objective
            << "; k/k_true = " << ratio.transpose() << "\n";
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(ratio[i], 1.0, 0.2) << "noisy k" << i + 1;
}

TEST(InverseProblem, RejectsAMalformedRecord) {
  const CaptureProblem p = optim_test::h1_problem(10.0, 2);
  InverseProblem ip = optim_test::record_of(p, p.grid.constant(p.criterion.trim), 10);
  ip.record.t[3] = ip.record.t[2];
  EXPECT_THROW(pilot_residuals(ip), std::invalid_argument);
}

}  // namespace
