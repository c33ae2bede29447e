#include "landsim/optim/capture.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "cvodes_session.hpp"
#include "landsim/airframe/jacobian.hpp"
#include "landsim/airframe/trim.hpp"

namespace landsim::optim {

State IntegrationTolerances::default_absolute() {
  State a;
  a << 1e-9, 1e-9, 1e-9, 1e-12, 1e-12, 1e-12, 1e-12, 1e-12, 1e-12, 1e-8, 1e-8, 1e-8;
  return a;
}

namespace {

using namespace detail;

// What the right-hand sides need; the Jacobians are cached per (t, x) since fB and fQB ask at the same point.
struct Context {
  Context(const CaptureProblem& p, const Eigen::VectorXd& th) : problem(p), theta(th), grid(p.grid_of(th)) {}
  const CaptureProblem& problem;
  const Eigen::VectorXd& theta;
  const ControlGrid grid;  // with θ's tf
  double cached_t = std::nan("");
  State cached_x = State::Constant(std::nan(""));
  airframe::Linearization lin;

  Controls u(double t) const { return grid.at(theta, t); }
  State f(double t, const State& x) const {
    return airframe::derivative<double>(x, u(t), problem.environment, *problem.aircraft, *problem.configuration,
                                        problem.model);
  }
  const airframe::Linearization& linearization(double t, const State& x) {
    if (t != cached_t || x != cached_x) {
      lin = airframe::jacobians(x, u(t), problem.environment, *problem.aircraft, *problem.configuration,
                                problem.model);
      cached_t = t;
      cached_x = x;
    }
    return lin;
  }
};


int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  const auto* c = static_cast<const Context*>(user);
  const State xdot = c->f(t, state_of(y));
  if (!xdot.allFinite()) return 1;  // recoverable: CVODES retries with a smaller step
  Eigen::Map<State>(N_VGetArrayPointer(ydot)) = xdot;
  return 0;
}

int running_cost(sunrealtype t, N_Vector y, N_Vector qdot, void* user) {
  const auto* c = static_cast<const Context*>(user);
  NV_Ith_S(qdot, 0) = c->problem.criterion.running(state_of(y), c->u(t));
  return 0;
}

// Backward state yB = [p (n); R (n × q, by column)], [A] (6) and the influence-function equation.
using InfluenceMatrix = Eigen::Matrix<double, kStateSize, kConstraintSize>;
struct AdjointPoint {
  Context& c;
  State x;
  const airframe::Linearization& lin;
  Eigen::Map<const State> p;
  Eigen::Map<const InfluenceMatrix> r;
};
AdjointPoint adjoint_point(sunrealtype t, N_Vector y, N_Vector yb, void* user) {
  auto& c = *static_cast<Context*>(user);
  const State x = state_of(y);
  const double* b = N_VGetArrayPointer(yb);
  return {c, x, c.linearization(t, x), Eigen::Map<const State>(b), Eigen::Map<const InfluenceMatrix>(b + kStateSize)};
}

int adjoint_rhs(sunrealtype t, N_Vector y, N_Vector yb, N_Vector ybdot, void* user) {
  const AdjointPoint a = adjoint_point(t, y, yb, user);
  double* bd = N_VGetArrayPointer(ybdot);
  Eigen::Map<State>{bd} = -a.lin.a.transpose() * a.p - a.c.problem.criterion.running_state_gradient(a.x);
  Eigen::Map<InfluenceMatrix>{bd + kStateSize} = -a.lin.a.transpose() * a.r;
  return 0;
}

// Backward quadratures for the gradients of J and Ψ in θ. The integrand of node k is φ_k(t)·h(t) with
// h = [∂L/∂u + pᵀ∂f/∂u, (R_iᵀ ∂f/∂u)_i] (4 × 6 values); φ_k is linear on each interval, so ∫φ_k h over an
// interval follows from the moments ∫h dt and ∫t·h dt over it: 48 quadratures, read at the nodes, instead of
// 6·4(N+1) of which all but 48 are zero at any time (CVODES's vector work per step grows with their number).
// With a free terminal time, 6 more: ∫H dt = ∫(L + pᵀf) dt and ∫R_iᵀf dt (the tf derivatives times tf).
// CVODES integrates q̇B from tf down to 0, so qB(t) = −∫_tf^t q̇B = ∫_t^tf h: the integrands enter with a minus sign.
constexpr int kMomentWidth = kControlSize * (1 + kConstraintSize);  // h's 24 values
constexpr int kTimeWidth = 1 + kConstraintSize;
int gradient_moments(sunrealtype t, N_Vector y, N_Vector yb, N_Vector qbdot, void* user) {
  const AdjointPoint a = adjoint_point(t, y, yb, user);
  const Controls u = a.c.u(t);
  Eigen::Matrix<double, kControlSize, 1 + kConstraintSize> h;
  h.col(0) = a.c.problem.criterion.running_control_gradient(u) + a.lin.b.transpose() * a.p;
  h.rightCols<kConstraintSize>() = a.lin.b.transpose() * a.r;
  auto q = view(qbdot);
  q.head<kMomentWidth>() = -h.reshaped();
  q.segment<kMomentWidth>(kMomentWidth) = -t * h.reshaped();
  if (a.c.problem.bounds.free_terminal_time) {
    const State f = a.c.f(t, a.x);
    q[2 * kMomentWidth] = -(a.c.problem.criterion.running(a.x, u) + a.p.dot(f));
    q.segment<kConstraintSize>(2 * kMomentWidth + 1) = -(a.r.transpose() * f);
  }
  return 0;
}

void configure_forward(Cvodes& s, Context& context, N_Vector y, const IntegrationTolerances& tol, double tf) {
  s.mem = CVodeCreate(CV_ADAMS, s.ctx);
  if (s.mem == nullptr) throw std::runtime_error("CVODES: CVodeCreate failed");
  check(CVodeInit(s.mem, rhs, 0.0, y), "CVodeInit");
  N_Vector atol = s.vector(kStateSize);
  view(atol) = tol.absolute;
  check(CVodeSVtolerances(s.mem, tol.relative, atol), "CVodeSVtolerances");
  check(CVodeSetUserData(s.mem, &context), "CVodeSetUserData");
  check(CVodeSetNonlinearSolver(s.mem, s.fixed_point(y)), "CVodeSetNonlinearSolver");
  check(CVodeSetMaxNumSteps(s.mem, tol.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetStopTime(s.mem, tf), "CVodeSetStopTime");
}

void validate(const CaptureProblem& p, const Eigen::VectorXd& theta) {
  if (p.aircraft == nullptr || p.configuration == nullptr)
    throw std::invalid_argument("CaptureProblem: aircraft and configuration are required");
  if (!(p.grid.tf > 0) || p.grid.intervals < 1) throw std::invalid_argument("CaptureProblem: need tf > 0, N ≥ 1");
  if (theta.size() != p.parameters())
    throw std::invalid_argument("CaptureProblem: θ has " + std::to_string(theta.size()) + " entries, the problem " +
                                std::to_string(p.parameters()));
  const DecisionBounds& b = p.bounds;
  if (!(b.lower.array() <= b.upper.array()).all() || !(b.tf_min >= 0) || !(b.tf_min <= b.tf_max))
    throw std::invalid_argument("CaptureProblem: bounds with lower > upper, or not 0 ≤ tf_min ≤ tf_max");
  if (b.free_terminal_time && !(theta[theta.size() - 1] > 0 && std::isfinite(theta[theta.size() - 1])))
    throw std::invalid_argument("CaptureProblem: θ's terminal time must be positive and finite");
}

const CaptureProblem& validated(const CaptureProblem& p, const Eigen::VectorXd& theta) {
  validate(p, theta);
  return p;
}

}  // namespace

Eigen::VectorXd CaptureProblem::constant(const Controls& u) const {
  Eigen::VectorXd theta(parameters());
  theta.head(grid.parameters()) = grid.constant(u);
  if (bounds.free_terminal_time) theta[theta.size() - 1] = grid.tf;
  return theta;
}

ControlGrid CaptureProblem::grid_of(const Eigen::VectorXd& theta) const {
  ControlGrid g = grid;
  if (bounds.free_terminal_time) g.tf = theta[theta.size() - 1];
  return g;
}

Eigen::VectorXd CaptureProblem::lower() const {
  Eigen::VectorXd v = constant(bounds.lower);
  if (bounds.free_terminal_time) v[v.size() - 1] = bounds.tf_min;
  return v;
}

Eigen::VectorXd CaptureProblem::upper() const {
  Eigen::VectorXd v = constant(bounds.upper);
  if (bounds.free_terminal_time) v[v.size() - 1] = bounds.tf_max;
  return v;
}

CaptureProblem glideslope_capture(const airframe::Aircraft& aircraft, const airframe::Configuration& configuration,
                                  const State& x0, double tf, int intervals, const CriterionWeights& weights,
                                  atmosphere::DensityModel density, const nav::IlsGeometry& ils) {
  CaptureProblem p;
  p.aircraft = &aircraft;
  p.configuration = &configuration;
  p.environment.density = density;
  p.x0 = x0;
  p.grid = {tf, intervals};
  p.criterion.k = weights;
  p.criterion.ils = ils;
  airframe::TrimRequest req;
  req.airspeed = x0.head<3>().norm();
  req.flight_path = -nav::received_glideslope_angle(p.criterion.ils);
  req.height = x0[kYg];
  req.environment = p.environment;
  p.criterion.trim = airframe::trim(aircraft, configuration, req).u;
  return p;
}

// The CVODES integration of one θ: the forward pass in the constructor (with the adjoint memory when the gradient
// may be asked), the backward pass on demand.
struct detail::CaptureSession {
  CaptureSession(const CaptureProblem& problem, Eigen::VectorXd th, bool checkpoints)
      : p(problem), theta(std::move(th)), context(validated(problem, theta), theta) {
    const IntegrationTolerances& tol = p.tolerances;
    const double tf = context.grid.tf;
    N_Vector y = s.vector(kStateSize);
    view(y) = p.x0;
    configure_forward(s, context, y, tol, tf);
    N_Vector q = s.vector(1);
    check(CVodeQuadInit(s.mem, running_cost, q), "CVodeQuadInit");
    check(CVodeQuadSStolerances(s.mem, tol.relative, tol.cost_absolute), "CVodeQuadSStolerances");
    check(CVodeSetQuadErrCon(s.mem, SUNTRUE), "CVodeSetQuadErrCon");
    sunrealtype t = 0;
    if (checkpoints) {
      check(CVodeAdjInit(s.mem, tol.checkpoint_steps, CV_HERMITE), "CVodeAdjInit");
      int count = 0;
      check(CVodeF(s.mem, tf, y, &t, CV_NORMAL, &count), "CVodeF");
    } else {
      check(CVode(s.mem, tf, y, &t, CV_NORMAL), "CVode");
    }
    check(CVodeGetQuad(s.mem, &t, q), "CVodeGetQuad");
    e.xf = state_of(y);
    if (!e.xf.allFinite()) throw std::runtime_error("capture: x(tf) is not finite");
    e.terminal_cost = p.criterion.terminal(e.xf);
    e.running_cost = NV_Ith_S(q, 0);
    e.cost = e.terminal_cost + e.running_cost;
    e.psi = Criterion::constraints(e.xf);
  }

  // Backward: p(tf) = (∂Φ/∂x)ᵀ, R(tf) = the unit columns of the Ψ states ([A] (7) without ν).
  void backward() {
    const IntegrationTolerances& tol = p.tolerances;
    const double tf = context.grid.tf;
    sunrealtype t = 0;
    int which = 0;
    check(CVodeCreateB(s.mem, CV_ADAMS, &which), "CVodeCreateB");
    N_Vector yb = s.vector(kStateSize * (1 + kConstraintSize));
    auto b = view(yb);
    b.head<kStateSize>() = p.criterion.terminal_gradient(e.xf);
    for (int i = 0; i < kConstraintSize; ++i) b[kStateSize * (1 + i) + kConstrainedStates[i]] = 1.0;
    check(CVodeInitB(s.mem, which, adjoint_rhs, tf, yb), "CVodeInitB");
    check(CVodeSStolerancesB(s.mem, which, tol.adjoint_relative, tol.adjoint_absolute), "CVodeSStolerancesB");
    check(CVodeSetUserDataB(s.mem, which, &context), "CVodeSetUserDataB");
    check(CVodeSetNonlinearSolverB(s.mem, which, s.fixed_point(yb)), "CVodeSetNonlinearSolverB");
    check(CVodeSetMaxNumStepsB(s.mem, which, tol.max_steps), "CVodeSetMaxNumStepsB");
    const bool free_tf = p.bounds.free_terminal_time;
    N_Vector qb = s.vector(2 * kMomentWidth + (free_tf ? kTimeWidth : 0));
    check(CVodeQuadInitB(s.mem, which, gradient_moments, qb), "CVodeQuadInitB");
    check(CVodeQuadSStolerancesB(s.mem, which, tol.adjoint_relative, tol.adjoint_absolute), "CVodeQuadSStolerancesB");
    check(CVodeSetQuadErrConB(s.mem, which, SUNFALSE), "CVodeSetQuadErrConB");  // the steps of p and R
    // The moments at each node, from tf down to 0 (CVODES's interpolation between its steps); interval k's
    // contributions to nodes k and k+1: φ_k = (t_{k+1} − t)/Δ, φ_{k+1} = (t − t_k)/Δ.
    const ControlGrid& grid = context.grid;
    const Eigen::Index np = theta.size();  // the nodes' 4(N+1), and tf when free
    Eigen::VectorXd g = Eigen::VectorXd::Zero((1 + kConstraintSize) * np);
    Eigen::VectorXd after = Eigen::VectorXd::Zero(view(qb).size());  // the moments from t_{k+1} to tf
    for (int k = grid.intervals - 1; k >= 0; --k) {
      const double tk = grid.spacing() * k, tk1 = k + 1 == grid.intervals ? tf : grid.spacing() * (k + 1);
      check(CVodeB(s.mem, tk, CV_NORMAL), "CVodeB");
      check(CVodeGetQuadB(s.mem, which, &t, qb), "CVodeGetQuadB");
      const Eigen::VectorXd here = view(qb);
      const Eigen::VectorXd m0 = here.head<kMomentWidth>() - after.head<kMomentWidth>();  // ∫h over the interval, ∫t·h:
      const Eigen::VectorXd m1 = here.segment<kMomentWidth>(kMomentWidth) - after.segment<kMomentWidth>(kMomentWidth);
      const Eigen::VectorXd left = (tk1 * m0 - m1) / (tk1 - tk), right = (m1 - tk * m0) / (tk1 - tk);
      for (int c = 0; c <= kConstraintSize; ++c) {  // c = 0: J; c = i + 1: Ψ_i
        g.segment<kControlSize>(c * np + kControlSize * k) += left.segment<kControlSize>(kControlSize * c);
        g.segment<kControlSize>(c * np + kControlSize * (k + 1)) += right.segment<kControlSize>(kControlSize * c);
      }
      after = here;
    }
    check(CVodeGetB(s.mem, which, &t, yb), "CVodeGetB");  // p(0)
    if (free_tf)
      for (int c = 0; c <= kConstraintSize; ++c) g[c * np + np - 1] = after[2 * kMomentWidth + c] / tf;

    e.has_gradient = true;
    e.adjoint_initial = view(yb).head<kStateSize>();
    e.cost_gradient = g.head(np);
    e.constraint_jacobian.resize(kConstraintSize, np);
    for (int i = 0; i < kConstraintSize; ++i) e.constraint_jacobian.row(i) = g.segment((i + 1) * np, np).transpose();
  }

  const CaptureProblem& p;
  const Eigen::VectorXd theta;
  Context context;  // refers to theta
  Cvodes s;
  CaptureEvaluation e;
};

CaptureForwardPass::CaptureForwardPass(const CaptureProblem& problem, Eigen::VectorXd theta)
    : session_(std::make_unique<detail::CaptureSession>(problem, std::move(theta), true)) {}
CaptureForwardPass::~CaptureForwardPass() = default;
CaptureForwardPass::CaptureForwardPass(CaptureForwardPass&&) noexcept = default;
CaptureForwardPass& CaptureForwardPass::operator=(CaptureForwardPass&&) noexcept = default;

const CaptureEvaluation& CaptureForwardPass::evaluation() const { return session_->e; }

const CaptureEvaluation& CaptureForwardPass::with_gradient() {
  if (!session_->e.has_gradient) session_->backward();
  return session_->e;
}

CaptureEvaluation evaluate_capture(const CaptureProblem& p, const Eigen::VectorXd& theta, bool gradient) {
  detail::CaptureSession session(p, theta, gradient);
  if (gradient) session.backward();
  return std::move(session.e);
}

std::vector<CaptureSample> simulate_capture(const CaptureProblem& p, const Eigen::VectorXd& theta, int samples) {
  validate(p, theta);
  if (samples < 1) throw std::invalid_argument("simulate_capture: need samples ≥ 1");
  Context context(p, theta);
  Cvodes s;
  N_Vector y = s.vector(kStateSize);
  view(y) = p.x0;
  configure_forward(s, context, y, p.tolerances, context.grid.tf);
  std::vector<CaptureSample> out;
  out.push_back({0.0, p.x0, context.u(0.0)});
  for (int i = 1; i <= samples; ++i) {
    const double tout = context.grid.tf * i / samples;
    sunrealtype t = 0;
    check(CVode(s.mem, tout, y, &t, CV_NORMAL), "CVode");
    out.push_back({t, state_of(y), context.u(t)});
  }
  return out;
}

}  // namespace landsim::optim
