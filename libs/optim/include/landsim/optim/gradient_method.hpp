#pragma once
// docs/specification.md §11, [A] (2)–(7) after Bryson & Ho (Applied Optimal Control, §7.4): the gradient-projection
// method with terminal constraints, on the control parameters θ of a ControlGrid. With the metric W (m × m, per
// control) and its parameter form W_θ = W ⊗ diag(∫φ_k dt) (the lumped ∫…W⁻¹…dt of [A]), g = dJ/dθ, G = dΨ/dθ:
//   I_JJ = gᵀ W_θ⁻¹ g,   I_ΨΨ = G W_θ⁻¹ Gᵀ,   I_JΨ = I_ΨJᵀ = gᵀ W_θ⁻¹ Gᵀ,
//   ν = −I_ΨΨ⁻¹ (δΨ + I_ΨJ),   δΨ = −ε·Ψ,   δθ = −W_θ⁻¹ (g + Gᵀ ν)
// ([A]: δu(t) = −W⁻¹ (∂L/∂u + [p + R ν]ᵀ ∂f/∂u)ᵀ). W_θ = W0_θ / s: the step scale s sets the cost-descent part
// (the constraint-restoring part, −ε W0⁻¹Gᵀ(G W0⁻¹Gᵀ)⁻¹Ψ, does not depend on it). Each step is accepted by an
// Armijo backtracking on the exact penalty J + Σ λ_i |Ψ_i| (λ_i ≥ |ν_i|, so δθ is a descent direction);
// s doubles after a full step and shrinks with the backtracking.
// Since W is arbitrary ([A]: "произвольная положительно определенная весовая матрица"), the option
// kQuasiNewton takes W_θ = a BFGS estimate of the Hessian of J + νᵀΨ in θ (the same formulas with a dense W_θ⁻¹,
// then an SQP step): far fewer iterations on the ill-conditioned capture problem (docs/optimization.md).
// Issue 17: with the problem's DecisionBounds, θ stays in its box (a parameter at a bound whose step points out is
// held there for the iteration, every trial point is projected onto the box), and a free tf is one more parameter
// (metric terminal_time_metric; it descends, the restoration of Ψ is the controls'); a full step that the penalty
// refuses is tried once more with Ψ restored at the trial point (the second-order correction).
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "landsim/optim/capture.hpp"

namespace landsim::optim {

enum class Metric {
  kFixed,       // W_θ = W0_θ / s, the steepest-descent form of [A] / Bryson & Ho
  kQuasiNewton  // W_θ⁻¹ by inverse BFGS updates on the gradient of J + νᵀΨ, from s0·W0_θ⁻¹
};

struct GradientIteration;

struct GradientOptions {
  Metric metric_update = Metric::kFixed;
  std::optional<Controls> metric;  // W per control; none: the Hessian of L in u, 2·(k4, k5, k6, k7)
  double terminal_time_metric = 1e-5;  // W of a free tf, per s² (docs/optimization.md "Free terminal time")
  // The largest step of a free tf at the start, s; then doubled after a full step it bounded, and set to the tf step
  // accepted after a backtracked one (a trust radius on tf alone; issue 17, docs/optimization.md).
  double terminal_time_radius = 1.0;
  // With kQuasiNewton, after a full step that the penalty refuses, one restoration of Ψ at the trial point before
  // backtracking ([A]'s fixed-metric method is kept as printed).
  bool second_order_correction = true;
  double epsilon = 1.0;            // δΨ = −ε·Ψ, 0 < ε ≤ 1 ([A] §2)
  // ‖Ψ‖ is the scaled maximum norm max_i |Ψ_i| / scale_i; converged when ≤ psi_tolerance.
  ConstraintVector psi_scale = (ConstraintVector() << 1.0, 0.01, 0.01, 0.01, 0.01).finished();  // m/s, rad/s ×3, rad
  double psi_tolerance = 1e-2;     // i.e. |Vz1| ≤ 1 cm/s, |ω| ≤ 1e-4 rad/s, |γ| ≤ 1e-4 rad
  double cost_tolerance = 1e-6;    // J stationary: |ΔJ| ≤ cost_tolerance·max(|J|, 1) over an accepted step
  int stationary_iterations = 3;   // … on this many consecutive iterations
  // Also required when > 0: the first-order optimality residual at W0, (g + Gᵀν0)ᵀ W0_θ⁻¹ (g + Gᵀν0), below this
  // fraction of its value at θ0 (the quasi-Newton metric's own decrement can be small while the gradient is not).
  double stationarity_tolerance = 0.0;
  int max_iterations = 60;
  double initial_control_step = 0.01;  // the first cost-descent step moves no control node by more than this
  int max_backtracks = 20;
  double scale_growth = 2.0;  // s ← growth·s after a full step, s ← α·s after a backtracked one
  // Called with each iteration's record as it is appended to the history (e.g. progress reports of a service).
  std::function<void(const GradientIteration&)> on_iteration;
};

struct GradientIteration {
  int iteration = 0;
  double cost = 0;                 // J
  double psi_norm = 0;             // scaled ‖Ψ‖
  double projected_gradient = 0;   // I_JJ − I_JΨ I_ΨΨ⁻¹ I_ΨJ at the metric of the step
  double stationarity = 0;         // the same at W0: (g + Gᵀν0)ᵀ W0_θ⁻¹ (g + Gᵀν0) (→ 0 at a KKT point)
  double scale = 0;                // s of the step taken from here (kFixed; 1 with kQuasiNewton)
  double step = 0;                 // the backtracking factor accepted (0: none)
};

enum class GradientStatus {
  kConverged,      // ‖Ψ‖ ≤ tolerance and J stationary
  kMaxIterations,  // the iteration budget ran out
  kStalled,        // no step along the direction lowered the penalty function
};

struct GradientResult {
  Eigen::VectorXd theta;
  CaptureEvaluation evaluation;  // at theta, with gradients
  ConstraintVector nu = ConstraintVector::Zero();  // the multiplier estimate −I_ΨΨ⁻¹ I_ΨJ at theta ([A] ν)
  std::vector<GradientIteration> history;  // one per iteration, from θ0
  int evaluations = 0;                      // forward passes: the start's and every trial point's (a gradient is
                                            // then the backward pass of the trial taken)
  int corrections = 0;                      // full steps accepted after a second-order correction
  int held = 0;                             // parameters held at a bound in the last iteration (DecisionBounds)
  GradientStatus status = GradientStatus::kMaxIterations;
};

// Scaled ‖Ψ‖ = max_i |Ψ_i| / scale_i.
double psi_norm(const ConstraintVector& psi, const ConstraintVector& scale);

GradientResult minimize_capture(const CaptureProblem& problem, const Eigen::VectorXd& theta0,
                                const GradientOptions& options = {});

}  // namespace landsim::optim
