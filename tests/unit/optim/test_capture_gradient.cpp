// docs/specification.md §11: the CVODES adjoint gradients of J and of each Ψ_i in the control parameters (and a free
// terminal time) equal central finite differences (relative error ≤ 1e-5).
#include <gtest/gtest.h>

#include <iostream>

#include "landsim/optim/capture.hpp"
#include "optim/h1_fixture.hpp"

using namespace landsim;
using namespace landsim::optim;

namespace {

// A control history with every channel moving, so that every term of f, L and Ψ is exercised.
Eigen::VectorXd manoeuvring_controls(const CaptureProblem& p) {
  Eigen::VectorXd theta = p.constant(p.criterion.trim);
  for (int k = 0; k < p.grid.nodes(); ++k) {
    const double s = std::sin(1.3 * k + 0.4);
    theta.segment<kControlSize>(kControlSize * k) += Controls(0.03 * s, 0.01 * std::cos(k), -0.01 * s, 0.02 * s);
  }
  return theta;
}

void expect_gradient_equals_finite_differences(const CaptureProblem& p) {
  const Eigen::VectorXd theta = manoeuvring_controls(p);
  const CaptureEvaluation e = evaluate_capture(p, theta, true);
  ASSERT_TRUE(e.has_gradient);
  const Eigen::Index n = theta.size();
  Eigen::VectorXd dj(n);
  ConstraintJacobian dpsi(kConstraintSize, n);
  const double h = 1e-4;  // throttle fraction, rad or s
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::VectorXd tp = theta, tm = theta;
    tp[i] += h;
    tm[i] -= h;
    const CaptureEvaluation ep = evaluate_capture(p, tp, false), em = evaluate_capture(p, tm, false);
    dj[i] = (ep.cost - em.cost) / (2 * h);
    dpsi.col(i) = (ep.psi - em.psi) / (2 * h);
  }
  const double ej = (e.cost_gradient - dj).norm() / dj.norm();
  std::cout << "  dJ/dθ: |adjoint| " << e.cost_gradient.norm() << ", relative error " << ej << "\n";
  EXPECT_LT(ej, 1e-5);
  for (int i = 0; i < kConstraintSize; ++i) {
    const double ei = (e.constraint_jacobian.row(i) - dpsi.row(i)).norm() / dpsi.row(i).norm();
    std::cout << "  dΨ" << i + 1 << "/dθ (" << kStateNames[kConstrainedStates[i]] << "): relative error " << ei
              << "\n";
    EXPECT_LT(ei, 1e-5) << "Ψ" << i + 1;
  }
}

TEST(CaptureGradient, AdjointEqualsFiniteDifferencesWithTheSeedWeights) {
  expect_gradient_equals_finite_differences(optim_test::h1_problem(30.0, 4));
}

// Issue 17: tf as the last parameter, dJ/dtf = (1/tf)∫(L + pᵀf) dt and dΨ_i/dtf = (1/tf)∫R_iᵀf dt (capture.hpp).
TEST(CaptureGradient, AdjointEqualsFiniteDifferencesWithAFreeTerminalTime) {
  CaptureProblem p = optim_test::h1_problem(25.0, 4);
  p.bounds.free_terminal_time = true;
  ASSERT_EQ(p.parameters(), p.grid.parameters() + 1);
  expect_gradient_equals_finite_differences(p);
}

TEST(CaptureGradient, AdjointEqualsFiniteDifferencesInWindWithThePrintedMomentEquations) {
  CaptureProblem p = optim_test::h1_problem(20.0, 5);
  p.environment.wind = {-5.0, 0.0, 3.0};
  p.model.gyroscopic = false;
  p.criterion.ils.localizer_x = 3000.0;  // the shipped ILS geometry instead of the seed's
  expect_gradient_equals_finite_differences(p);
}

TEST(CaptureGradient, TheAdjointAtTheStartIsTheSensitivityToTheInitialState) {
  // p(0) = dJ/dx0 (the [A] (6) adjoint without ν): checked on the height and the lateral offset.
  CaptureProblem p = optim_test::h1_problem(20.0, 4);
  const Eigen::VectorXd theta = manoeuvring_controls(p);
  const CaptureEvaluation e = evaluate_capture(p, theta, true);
  // Steps large enough that the integration noise (~1e-10·J) stays below the figure checked.
  const std::array<std::pair<int, double>, 4> steps{{{kYg, 5.0}, {kZg, 5.0}, {kVy, 0.05}, {kWz, 1e-3}}};
  for (const auto& [i, h] : steps) {
    CaptureProblem pp = p, pm = p;
    pp.x0[i] += h;
    pm.x0[i] -= h;
    const double fd = (evaluate_capture(pp, theta, false).cost - evaluate_capture(pm, theta, false).cost) / (2 * h);
    // (the floor: the adjoint's absolute tolerance 1e-10 accumulated over tf, and the FD noise)
    EXPECT_NEAR(e.adjoint_initial[i], fd, 1e-4 * std::abs(fd) + 1e-9) << kStateNames[i];
  }
}

TEST(CaptureGradient, RejectsAMismatchedParameterVector) {
  const CaptureProblem p = optim_test::h1_problem(10.0, 3);
  EXPECT_THROW(evaluate_capture(p, Eigen::VectorXd::Zero(5), true), std::invalid_argument);
}

TEST(CaptureGradient, RejectsCrossedBoundsAndANonPositiveFreeTerminalTime) {
  CaptureProblem p = optim_test::h1_problem(10.0, 3);
  p.bounds.lower[3] = 0.1;
  p.bounds.upper[3] = -0.1;
  EXPECT_THROW(evaluate_capture(p, p.constant(p.criterion.trim), false), std::invalid_argument);
  p.bounds = {};
  p.bounds.free_terminal_time = true;
  Eigen::VectorXd theta = p.constant(p.criterion.trim);
  theta[theta.size() - 1] = -1.0;
  EXPECT_THROW(evaluate_capture(p, theta, false), std::invalid_argument);
  EXPECT_THROW(evaluate_capture(p, p.grid.constant(p.criterion.trim), false), std::invalid_argument);  // no tf
}

}  // namespace

// Issue 17: a forward pass that keeps its checkpoints (the gradient method's trial points) gives evaluate_capture's
// figures bit for bit, without the gradient and then with it (its backward pass alone, once).
TEST(CaptureGradient, AKeptForwardPassGivesTheSameFiguresBitForBit) {
  for (const bool free_tf : {false, true}) {
    CaptureProblem p = optim_test::h1_problem(25.0, 4);
    p.bounds.free_terminal_time = free_tf;
    const Eigen::VectorXd theta = manoeuvring_controls(p);
    const CaptureEvaluation plain = evaluate_capture(p, theta, false), full = evaluate_capture(p, theta, true);
    CaptureForwardPass pass(p, theta);
    EXPECT_FALSE(pass.evaluation().has_gradient);
    EXPECT_EQ(pass.evaluation().cost, plain.cost) << free_tf;
    EXPECT_TRUE(pass.evaluation().psi == plain.psi) << free_tf;
    EXPECT_TRUE(pass.evaluation().xf == plain.xf) << free_tf;
    const CaptureEvaluation& e = pass.with_gradient();
    ASSERT_TRUE(e.has_gradient);
    EXPECT_EQ(e.cost, full.cost);
    EXPECT_TRUE(e.cost_gradient == full.cost_gradient) << free_tf;
    EXPECT_TRUE(e.constraint_jacobian == full.constraint_jacobian) << free_tf;
    EXPECT_TRUE(e.adjoint_initial == full.adjoint_initial) << free_tf;
    EXPECT_EQ(&pass.with_gradient(), &e);  // the backward pass is run once
  }
}
