#include "landsim/optim/gradient_method.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace landsim::optim {

double psi_norm(const ConstraintVector& psi, const ConstraintVector& scale) {
  return psi.cwiseQuotient(scale).cwiseAbs().maxCoeff();
}

namespace {

constexpr double kSmallestTerminalTimeRadius = 1e-3;  // s: a backtracked step never shrinks the tf radius below this

// W0_θ⁻¹ as a diagonal: node k, control j ↦ 1 / (W_j · ∫φ_k dt); a free tf ↦ 1 / W_tf.
Eigen::VectorXd inverse_metric(const CaptureProblem& p, const Controls& w, double w_tf) {
  if ((w.array() <= 0).any() || !(w_tf > 0)) throw std::invalid_argument("minimize_capture: the metric W must be positive");
  Eigen::VectorXd m(p.parameters());
  for (int k = 0; k < p.grid.nodes(); ++k)
    m.segment<kControlSize>(kControlSize * k) = w.cwiseInverse() / p.grid.node_weight(k);
  if (p.bounds.free_terminal_time) m[m.size() - 1] = 1.0 / w_tf;
  return m;
}

// The metric restricted to the parameters not held at a bound (their rows and columns zero): they do not move.
Eigen::MatrixXd free_part(const Eigen::MatrixXd& winv, const std::vector<bool>& held) {
  Eigen::MatrixXd w = winv;
  for (Eigen::Index i = 0; i < w.rows(); ++i)
    if (held[i]) {
      w.row(i).setZero();
      w.col(i).setZero();
    }
  return w;
}

using Matrix5 = Eigen::Matrix<double, kConstraintSize, kConstraintSize>;

// The minimum-norm step in the metric W⁻¹ that takes G·δθ to −Ψ: ν = (G W⁻¹ Gᵀ)⁻¹Ψ, step = −W⁻¹Gᵀν.
struct Restoration {
  ConstraintVector nu;
  Eigen::VectorXd step;
};
Restoration restoration(const ConstraintJacobian& G, const Eigen::MatrixXd& winv, const ConstraintVector& psi) {
  const Eigen::MatrixXd wG = winv * G.transpose();
  const Eigen::LDLT<Matrix5> solve(G * wG);
  if (solve.info() != Eigen::Success || !(solve.vectorD().array() > 0).all())
    throw std::runtime_error("minimize_capture: I_ΨΨ is singular (the controls do not reach Ψ)");
  Restoration r{solve.solve(psi), {}};
  r.step = -(wG * r.nu);
  return r;
}

// One step of [A] at the metric W⁻¹ (per unit s): the influence integrals I_ΨΨ = G W⁻¹ Gᵀ, I_ΨJ = G W⁻¹ g,
// I_JJ = gᵀ W⁻¹ g; ν0 = −I_ΨΨ⁻¹ I_ΨJ; the projected gradient −W⁻¹(g + Gᵀν0); and the restoration of εΨ in the metric
// `restore_winv` (W⁻¹, or W⁻¹ without a free tf's row and column).
struct Direction {
  ConstraintVector nu0, restore_nu;
  Eigen::VectorXd descent, restore;
  double projected_gradient;  // I_JJ − I_JΨ I_ΨΨ⁻¹ I_ΨJ
};

Direction direction(const CaptureEvaluation& e, const Eigen::MatrixXd& winv, const Eigen::MatrixXd& restore_winv,
                    double epsilon) {
  const Eigen::VectorXd& g = e.cost_gradient;
  const ConstraintJacobian& G = e.constraint_jacobian;
  const Eigen::VectorXd wg = winv * g;
  const Eigen::MatrixXd wG = winv * G.transpose();
  const Matrix5 i_psipsi = G * wG;
  const ConstraintVector i_psij = G * wg;
  const Eigen::LDLT<Matrix5> solve(i_psipsi);
  if (solve.info() != Eigen::Success || !(solve.vectorD().array() > 0).all())
    throw std::runtime_error("minimize_capture: I_ΨΨ is singular (the controls do not reach Ψ)");
  Direction d;
  d.nu0 = -solve.solve(i_psij);
  d.projected_gradient = std::max(g.dot(wg) + i_psij.dot(d.nu0), 0.0);
  d.descent = -(wg + wG * d.nu0);
  const Restoration r = restoration(G, restore_winv, e.psi);
  d.restore_nu = r.nu;
  d.restore = epsilon * r.step;
  return d;
}

}  // namespace

GradientResult minimize_capture(const CaptureProblem& problem, const Eigen::VectorXd& theta0,
                                const GradientOptions& o) {
  const CriterionWeights& k = problem.criterion.k;
  const Controls metric = o.metric.value_or(Controls(2 * k.k4, 2 * k.k5, 2 * k.k6, 2 * k.k7));
  const Eigen::VectorXd w0inv = inverse_metric(problem, metric, o.terminal_time_metric);
  const bool bfgs = o.metric_update == Metric::kQuasiNewton;
  const Eigen::MatrixXd w0 = w0inv.asDiagonal();
  Eigen::MatrixXd winv = w0;  // W_θ⁻¹ up to the scale s (kFixed) or the BFGS estimate
  // The box of θ (issue 17): a start outside it is moved onto it, and every trial point is projected onto it.
  const Eigen::VectorXd lower = problem.lower(), upper = problem.upper();
  const auto project = [&](const Eigen::VectorXd& theta) { return theta.cwiseMax(lower).cwiseMin(upper).eval(); };
  const Eigen::Index controls = problem.grid.parameters();

  GradientResult r;
  if (theta0.size() != problem.parameters())
    throw std::invalid_argument("minimize_capture: θ0 has " + std::to_string(theta0.size()) + " entries, the problem " +
                                std::to_string(problem.parameters()));
  r.theta = project(theta0);
  r.evaluation = evaluate_capture(problem, r.theta, true);
  r.evaluations = 1;
  double s = 0;  // set from the first gradient
  ConstraintVector lambda = ConstraintVector::Zero();
  double previous_cost = std::numeric_limits<double>::quiet_NaN();
  int stationary = 0;
  double stationarity0 = 0;
  double tf_radius = o.terminal_time_radius;
  const auto record = [&](const GradientIteration& rec) {
    r.history.push_back(rec);
    if (o.on_iteration) o.on_iteration(rec);
  };

  for (int it = 0;; ++it) {
    const CaptureEvaluation& e = r.evaluation;
    const Eigen::VectorXd& g = e.cost_gradient;
    const ConstraintJacobian& G = e.constraint_jacobian;
    if (s == 0) {  // the first cost-descent step moves no node by more than initial_control_step
      const Direction d0 = direction(e, winv, winv, o.epsilon);
      const double peak = d0.descent.head(controls).cwiseAbs().maxCoeff();
      s = peak > 0 ? o.initial_control_step / peak : 1.0;
      if (bfgs) {  // the estimate carries the scale from here on
        winv *= s;
        s = 1.0;
      }
    }
    // The active set: a parameter at a bound is held there while the step would take it out of the box (gradient
    // projection on bounds, Nocedal & Wright, Numerical Optimization, 2nd ed., §16.7), the others move.
    std::vector<bool> held(static_cast<std::size_t>(r.theta.size()), false);
    Direction dir;
    // A free tf takes part in the descent, not in the restoration of Ψ: in a metric where tf is cheap to move, the
    // minimum-norm restoration would move tf alone (Ψ depends on it strongly: dVz1/dtf ≈ 0.13 m/s² from H1).
    Eigen::MatrixXd restore_metric;
    for (bool more = true; more;) {
      const Eigen::MatrixXd w = free_part(winv, held);
      restore_metric = w;
      if (problem.bounds.free_terminal_time) {
        std::vector<bool> without_tf = held;
        without_tf.back() = true;
        restore_metric = free_part(winv, without_tf);
      }
      dir = direction(e, w, restore_metric, o.epsilon);
      const Eigen::VectorXd step = s * dir.descent + dir.restore;
      more = false;
      for (Eigen::Index i = 0; i < step.size(); ++i)
        if (!held[i] && ((r.theta[i] <= lower[i] && step[i] < 0) || (r.theta[i] >= upper[i] && step[i] > 0)))
          held[i] = more = true;
    }
    r.held = static_cast<int>(std::count(held.begin(), held.end(), true));
    const ConstraintVector& nu0 = dir.nu0;
    const Eigen::VectorXd& descent = dir.descent;
    const Eigen::VectorXd& restore = dir.restore;
    const ConstraintVector& restore_nu = dir.restore_nu;
    r.nu = nu0;

    GradientIteration rec;
    rec.iteration = it;
    rec.cost = e.cost;
    rec.psi_norm = psi_norm(e.psi, o.psi_scale);
    rec.projected_gradient = dir.projected_gradient;
    const Eigen::MatrixXd w0_free = free_part(w0, held);
    rec.stationarity = bfgs ? direction(e, w0_free, w0_free, o.epsilon).projected_gradient : dir.projected_gradient;
    if (it == 0) stationarity0 = rec.stationarity;

    const bool feasible = rec.psi_norm <= o.psi_tolerance;
    const bool flat = std::isfinite(previous_cost) &&
                      std::abs(previous_cost - e.cost) <= o.cost_tolerance * std::max(std::abs(e.cost), 1.0);
    const bool kkt = o.stationarity_tolerance <= 0 || rec.stationarity <= o.stationarity_tolerance * stationarity0;
    stationary = feasible && flat && kkt ? stationary + 1 : 0;
    if (stationary >= o.stationary_iterations) {
      r.status = GradientStatus::kConverged;
      record(rec);
      return r;
    }
    if (it >= o.max_iterations) {
      r.status = GradientStatus::kMaxIterations;
      record(rec);
      return r;
    }

    Eigen::VectorXd delta = s * descent + restore;
    // A free tf moves at most tf_radius a step (the whole step scaled with it): the valley that the full
    // quasi-Newton step overshoots (docs/optimization.md §4a, "A trust radius on tf").
    bool tf_bounded = false;
    if (problem.bounds.free_terminal_time && std::abs(delta[delta.size() - 1]) > tf_radius) {
      delta *= tf_radius / std::abs(delta[delta.size() - 1]);
      tf_bounded = true;
    }
    // The full multiplier of this step (W = W0/s), and the exact-penalty weights λ_i ≥ |ν_i|.
    const ConstraintVector nu = nu0 + (o.epsilon / s) * restore_nu;
    lambda = lambda.cwiseMax(1.5 * nu.cwiseAbs());
    const auto merit = [&](const CaptureEvaluation& x) { return x.cost + lambda.dot(x.psi.cwiseAbs()); };
    const double m0 = merit(e);
    const double slope = g.dot(delta) - o.epsilon * lambda.dot(e.psi.cwiseAbs());
    rec.scale = s;

    double alpha = 1.0;
    std::optional<CaptureForwardPass> accepted;  // the trial taken, its checkpoints kept for its gradient
    const Eigen::VectorXd theta_before = r.theta;
    const auto acceptable = [&](const CaptureEvaluation& et, double a) {
      return merit(et) <= m0 + 1e-4 * a * std::min(slope, 0.0);
    };
    for (int bt = 0; bt <= o.max_backtracks; ++bt, alpha *= 0.5) {
      const Eigen::VectorXd trial = project(r.theta + alpha * delta);
      ++r.evaluations;
      try {
        CaptureForwardPass pass(problem, trial);
        if (acceptable(pass.evaluation(), alpha)) {
          accepted = std::move(pass);
          r.theta = trial;
          break;
        }
        if (bt == 0 && bfgs && o.second_order_correction) {
          // A full step that the penalty refuses for Ψ's curvature (the Maratos effect): restore Ψ at the trial
          // point with this point's G before backtracking (Nocedal & Wright, Numerical Optimization §15.6).
          const Eigen::VectorXd corrected = project(trial + restoration(G, restore_metric, pass.evaluation().psi).step);
          ++r.evaluations;
          CaptureForwardPass corrected_pass(problem, corrected);
          if (acceptable(corrected_pass.evaluation(), 1.0)) {
            accepted = std::move(corrected_pass);
            r.theta = corrected;
            ++r.corrections;
            break;
          }
        }
      } catch (const std::runtime_error&) {
        // a diverging trial counts as a failure
      }
    }
    if (!accepted) {
      r.status = GradientStatus::kStalled;
      record(rec);
      return r;
    }
    rec.step = alpha;
    if (problem.bounds.free_terminal_time) {  // a trust radius on tf: grown by a full step it bounded, else cut
      if (alpha < 1.0) tf_radius = std::max(alpha * std::abs(delta[delta.size() - 1]), kSmallestTerminalTimeRadius);
      else if (tf_bounded) tf_radius *= 2.0;
    }
    record(rec);
    previous_cost = e.cost;
    CaptureEvaluation next = accepted->with_gradient();  // its backward pass only: the forward pass is the trial's
    if (bfgs) {
      // Inverse BFGS on the gradient of the Lagrangian J + νᵀΨ (ν of this step); skipped without curvature.
      const Eigen::VectorXd d = r.theta - theta_before;
      const Eigen::VectorXd y =
          next.cost_gradient - g + (next.constraint_jacobian - G).transpose() * nu;
      const double dy = d.dot(y);
      if (dy > 1e-12 * d.norm() * y.norm()) {
        if (it == 0) winv *= dy / y.dot(winv * y);  // Shanno–Phua scaling of the initial estimate
        const double rho = 1.0 / dy;
        const Eigen::VectorXd hy = winv * y;
        winv += rho * rho * (y.dot(hy) + dy) * (d * d.transpose()) - rho * (hy * d.transpose() + d * hy.transpose());
      }
    } else {
      s *= alpha == 1.0 ? o.scale_growth : alpha;
    }
    r.evaluation = std::move(next);
  }
}

}  // namespace landsim::optim
