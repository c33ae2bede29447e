// Rosenbrock's rotating-coordinates minimiser (docs/specification.md §12's search): the banana, a badly scaled
// quadratic, bounds handled by the caller.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <Eigen/Geometry>

#include "landsim/optim/rosenbrock.hpp"

using namespace landsim::optim;

namespace {

TEST(Rosenbrock, FindsTheMinimumOfTheBananaFunction) {
  const auto banana = [](const Eigen::VectorXd& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  const RosenbrockResult r = rosenbrock_minimize(banana, Eigen::Vector2d(-1.2, 1.0));
  std::cout << "  banana: " << r.evaluations << " evaluations, " << r.stages << " stages, f " << r.f << "\n";
  EXPECT_EQ(r.status, RosenbrockStatus::kStepTolerance);
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
  EXPECT_NEAR(r.x[1], 1.0, 2e-6);
  EXPECT_LT(r.f, 1e-12);
  EXPECT_LT(r.evaluations, 5000);
}

TEST(Rosenbrock, HandlesABadlyScaledRotatedQuadratic) {
  // Hessian eigenvalues 1e4, 1, 1e-2 (condition 1e6) in axes rotated away from the coordinates.
  Eigen::Matrix3d q;
  q = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d h = q * Eigen::Vector3d(1e4, 1.0, 1e-2).asDiagonal() * q.transpose();
  const Eigen::Vector3d xmin(1.0, -2.0, 0.5);
  const auto f = [&](const Eigen::VectorXd& x) { return 0.5 * (x - xmin).dot(h * (x - xmin)) + 3.0; };
  RosenbrockOptions opt;
  opt.max_evaluations = 50000;
  const RosenbrockResult r = rosenbrock_minimize(f, Eigen::Vector3d::Zero(), opt);
  std::cout << "  quadratic: " << r.evaluations << " evaluations, " << r.stages << " stages, |x − x*| "
            << (r.x - xmin).norm() << "\n";
  EXPECT_EQ(r.status, RosenbrockStatus::kStepTolerance);
  EXPECT_LT((r.x - xmin).norm(), 1e-5);
  EXPECT_NEAR(r.f, 3.0, 1e-10);
}

TEST(Rosenbrock, BoundsByThePenaltyOfTheCaller) {
  // min (x − 3)² + (y + 1)² on 0 ≤ x ≤ 2, y ≥ 0: the solution (2, 0) on the corner. Quadratic penalty μ·violation²
  // moves it to (2 + 1/(1 + μ), −1/(1 + μ)).
  const double mu = 1e6;
  const auto f = [&](const Eigen::VectorXd& v) {
    const double x = v[0], y = v[1];
    const double over = std::max(0.0, x - 2.0) + std::max(0.0, -x), under = std::max(0.0, -y);
    return std::pow(x - 3, 2) + std::pow(y + 1, 2) + mu * (over * over + under * under);
  };
  const RosenbrockResult r = rosenbrock_minimize(f, Eigen::Vector2d(0.5, 0.5));
  EXPECT_NEAR(r.x[0], 2.0 + 1.0 / (1.0 + mu), 1e-7);
  EXPECT_NEAR(r.x[1], -1.0 / (1.0 + mu), 1e-7);
}

TEST(Rosenbrock, TreatsANonFiniteValueAsAFailure) {
  // A barrier: +inf outside x > 0; the minimum of x − log x is at 1.
  const auto f = [](const Eigen::VectorXd& x) {
    return x[0] > 0 ? x[0] - std::log(x[0]) : std::numeric_limits<double>::infinity();
  };
  RosenbrockOptions opt;
  opt.initial_step = Eigen::VectorXd::Constant(1, 5.0);  // the first trial lands outside
  const RosenbrockResult r = rosenbrock_minimize(f, Eigen::VectorXd::Constant(1, 3.0), opt);
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
}

TEST(Rosenbrock, StopsAtTheEvaluationBudgetAndOnAFlatStage) {
  const auto banana = [](const Eigen::VectorXd& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  RosenbrockOptions opt;
  opt.max_evaluations = 50;
  RosenbrockResult r = rosenbrock_minimize(banana, Eigen::Vector2d(-1.2, 1.0), opt);
  EXPECT_EQ(r.status, RosenbrockStatus::kMaxEvaluations);
  EXPECT_EQ(r.evaluations, 50);
  EXPECT_LT(r.f, banana(Eigen::Vector2d(-1.2, 1.0)));
  opt.max_evaluations = 20000;
  opt.f_tolerance = 1e-3;
  r = rosenbrock_minimize(banana, Eigen::Vector2d(-1.2, 1.0), opt);
  EXPECT_EQ(r.status, RosenbrockStatus::kFunctionTolerance);
}

TEST(Rosenbrock, RejectsBadOptions) {
  const auto f = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  RosenbrockOptions opt;
  opt.contraction = 1.5;
  EXPECT_THROW(rosenbrock_minimize(f, Eigen::Vector2d(1, 1), opt), std::invalid_argument);
  EXPECT_THROW(rosenbrock_minimize(f, Eigen::VectorXd(), {}), std::invalid_argument);
  opt = {};
  opt.initial_step = Eigen::Vector3d::Ones();
  EXPECT_THROW(rosenbrock_minimize(f, Eigen::Vector2d(1, 1), opt), std::invalid_argument);
}

}  // namespace
