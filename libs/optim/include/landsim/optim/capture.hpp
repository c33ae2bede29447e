#pragma once
// docs/specification.md §11: the direct problem of the glideslope capture — from x(0) = x0 (e.g. [A] Table 1, point H1)
// fly the controls θ on a ControlGrid for a fixed time tf; the criterion J of [A] (1) and the terminal constraints Ψ.
// The forward pass and the backward adjoint pass ([A] (6), (7) and the influence functions R) are CVODES
// forward/adjoint integrations (CVodeF, CVodeB) with quadratures:
//   forward   ẋ = f(x, u(t)),                          x(0) = x0,      J_L = ∫ L dt (quadrature)
//   backward  ṗ = −(∂f/∂x)ᵀ p − (∂L/∂x)ᵀ,              p(tf) = (∂Φ/∂x)ᵀ
//             Ṙ = −(∂f/∂x)ᵀ R,                          R_ij(tf) = δ(i, Ψ-state j)
//   gradients dJ/dθ_k = ∫ φ_k·[∂L/∂u + pᵀ ∂f/∂u]ᵀ dt,   dΨ_i/dθ_k = ∫ φ_k·[R_iᵀ ∂f/∂u]ᵀ dt.
// With ν, p + R·ν is the adjoint of [A] (7) (p_i(tf) = ν_i on the Ψ states, ∂Φ/∂x_i elsewhere).
// A free terminal time (issue 17; [A] (3)) is one more parameter, tf, the last entry of θ: the controls are
// functions of t/tf (the grid stretches with tf), so with H = L + pᵀf
//   dJ/dtf = (1/tf) ∫ H dt,   dΨ_i/dtf = (1/tf) ∫ R_iᵀ f dt,
// whose zero with ν, dJ/dtf + νᵀ dΨ/dtf = 0, is the discretised problem's transversality condition.
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "landsim/airframe/dynamics.hpp"
#include "landsim/optim/control_grid.hpp"
#include "landsim/optim/criterion.hpp"

namespace landsim::optim {

struct IntegrationTolerances {
  double relative = 1e-10;
  State absolute = default_absolute();  // forward, per state
  double cost_absolute = 1e-12;         // the running cost's quadrature
  // p and R (the gradient quadratures are integrated on their steps): the gradient to ~1e-6 of itself, what the
  // line search needs (docs/optimization.md "Cost of a gradient"); 1e-10 / 1e-12 cost twice the time.
  double adjoint_relative = 1e-8;
  double adjoint_absolute = 1e-10;
  int checkpoint_steps = 100;           // CVodeAdjInit: steps between checkpoints (Hermite interpolation)
  long max_steps = 200000;

  static State default_absolute();
};

// The decision variables' bounds (issue 17): each control's node values within [lower, upper] — so u(t), piecewise
// linear between them, everywhere —, and with free_terminal_time tf within [tf_min, tf_max].
struct DecisionBounds {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  Controls lower = Controls::Constant(-kNone);
  Controls upper = Controls::Constant(kNone);
  bool free_terminal_time = false;
  double tf_min = 0;
  double tf_max = kNone;
};

struct CaptureProblem {
  const airframe::Aircraft* aircraft = nullptr;
  const airframe::Configuration* configuration = nullptr;
  airframe::Environment environment;
  airframe::ModelOptions model;
  State x0 = State::Zero();
  ControlGrid grid;  // with a free terminal time, grid.tf is only the start's: θ's last entry is tf
  Criterion criterion;
  IntegrationTolerances tolerances;
  DecisionBounds bounds;

  Eigen::Index parameters() const { return grid.parameters() + (bounds.free_terminal_time ? 1 : 0); }
  // θ holding u constant (and tf = grid.tf when free).
  Eigen::VectorXd constant(const Controls& u) const;
  // The grid that θ flies: grid, with θ's tf when the terminal time is free.
  ControlGrid grid_of(const Eigen::VectorXd& theta) const;
  // θ's bounds, entry by entry (±∞ where none).
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
};

// The capture problem from x0 with the seed's weights: the balance controls δT0…δэ0 are the trim of the aircraft on
// the ILS's glide path as received (3° for the seed's) at x0's ground speed |V| and height, in still air of the
// environment's density law (docs/optimization.md); the criterion's deviations are from that ILS. Throws what
// airframe::trim throws when no such trim exists.
CaptureProblem glideslope_capture(const airframe::Aircraft& aircraft, const airframe::Configuration& configuration,
                                  const State& x0, double tf, int intervals,
                                  const CriterionWeights& weights = CriterionWeights{},
                                  atmosphere::DensityModel density = atmosphere::DensityModel::kSeedLaw,
                                  const nav::IlsGeometry& ils = Criterion::seed_ils());

using ConstraintJacobian = Eigen::Matrix<double, kConstraintSize, Eigen::Dynamic>;

struct CaptureEvaluation {
  double cost = 0;           // J
  double terminal_cost = 0;  // Φ(x(tf))
  double running_cost = 0;   // ∫L dt
  State xf = State::Zero();
  ConstraintVector psi = ConstraintVector::Zero();
  bool has_gradient = false;
  Eigen::VectorXd cost_gradient;         // dJ/dθ
  ConstraintJacobian constraint_jacobian;  // dΨ/dθ
  State adjoint_initial = State::Zero();   // p(0) = dJ/dx0 (without ν)
};

// Throws std::runtime_error when CVODES fails (e.g. the trajectory diverges) or x(tf) is not finite.
CaptureEvaluation evaluate_capture(const CaptureProblem& problem, const Eigen::VectorXd& theta, bool gradient);

namespace detail {
struct CaptureSession;  // capture.cpp: the CVODES integration of one θ
}

// One forward pass that keeps CVODES's checkpoints, so that its gradient is the backward pass alone: the gradient
// method evaluates its trial points so, and the accepted one's gradient does not fly the forward pass again
// (docs/optimization.md "Cost of a gradient"). The same figures as evaluate_capture, bit for bit. Throws what
// evaluate_capture throws; the problem must outlive the pass.
class CaptureForwardPass {
 public:
  CaptureForwardPass(const CaptureProblem& problem, Eigen::VectorXd theta);
  ~CaptureForwardPass();
  CaptureForwardPass(CaptureForwardPass&&) noexcept;
  CaptureForwardPass& operator=(CaptureForwardPass&&) noexcept;
  const CaptureEvaluation& evaluation() const;  // J, Ψ, x(tf); no gradient
  // The evaluation with dJ/dθ, dΨ/dθ and p(0) (the backward pass, run on the first call).
  const CaptureEvaluation& with_gradient();

 private:
  std::unique_ptr<detail::CaptureSession> session_;
};

struct CaptureSample {
  double t;
  State x;
  Controls u;
};
// The forward trajectory at `samples` + 1 equally spaced instants over [0, tf] (for tests, plots, §12 records).
std::vector<CaptureSample> simulate_capture(const CaptureProblem& problem, const Eigen::VectorXd& theta, int samples);

}  // namespace landsim::optim
