#pragma once
// Rosenbrock's method of rotating coordinates (H. H. Rosenbrock, "An automatic method for finding the greatest
// or least value of a function", Computer J. 3, 1960), the search of [A] §2 for the inverse problem
// (docs/specification.md §12). Derivative-free: n orthonormal directions, one step length each; a trial along a
// direction that lowers f is a success (the step grows by `expansion`), otherwise a failure (the step reverses and
// shrinks by `contraction`). A stage ends when every direction has had a success and a failure; the directions are then
// rotated onto the stage's progress (Gram–Schmidt, here by Householder QR) so the first points along it.
// Bounds are the caller's business (a penalty or a change of variables inside f).
#include <Eigen/Core>
#include <functional>

namespace landsim::optim {

struct RosenbrockOptions {
  Eigen::VectorXd initial_step;   // per coordinate; empty: 0.1·max(|x0_i|, 1)
  double expansion = 3.0;         // Rosenbrock's α
  double contraction = 0.5;       // Rosenbrock's β (the step becomes −β·step)
  double step_tolerance = 1e-10;  // stop when every |step_i| < step_tolerance·max(‖x‖, 1)
  double f_tolerance = 0.0;       // stop when a whole stage lowers f by ≤ f_tolerance·max(|f|, 1) (0: off)
  int max_evaluations = 20000;
};

enum class RosenbrockStatus {
  kStepTolerance,      // converged: the steps shrank below the tolerance
  kFunctionTolerance,  // converged: a stage gained less than f_tolerance
  kMaxEvaluations,     // stopped: the evaluation budget ran out
};

struct RosenbrockResult {
  Eigen::VectorXd x;
  double f = 0;
  int evaluations = 0;
  int stages = 0;  // completed rotations
  RosenbrockStatus status = RosenbrockStatus::kMaxEvaluations;
};

using Objective = std::function<double(const Eigen::VectorXd&)>;

// A non-finite f counts as a failure (so f may return +inf outside its domain).
RosenbrockResult rosenbrock_minimize(const Objective& f, const Eigen::VectorXd& x0, const RosenbrockOptions& opt = {});

}  // namespace landsim::optim
