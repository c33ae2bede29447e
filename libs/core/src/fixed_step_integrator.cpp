#include "landsim/core/fixed_step_integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace landsim {
namespace {

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("ARKode: ") + what + " failed with flag " + std::to_string(flag));
}

// The classical RK4 weights, for ARKode's tableau and the step by hand.
constexpr double kB1 = 1.0 / 6.0, kB2 = 1.0 / 3.0;

// The classical RK4 Butcher tableau (not among ARKode's built-in ERK tables).
ARKodeButcherTable classical_rk4(SUNContext) {
  const sunrealtype c[4] = {0.0, 0.5, 0.5, 1.0};
  const sunrealtype a[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1.0, 0};
  const sunrealtype b[4] = {kB1, kB2, kB2, kB1};
  return ARKodeButcherTable_Create(4, 4, 0, const_cast<sunrealtype*>(c), const_cast<sunrealtype*>(a),
                                   const_cast<sunrealtype*>(b), nullptr);
}

}  // namespace

struct FixedStepIntegrator::Impl {
  int size;
  Rhs rhs;
  Event event;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  std::vector<double> k1, k2, k3, k4, stage;  // the fast step's stages

  // One RK4 step of y (in place) with classical_rk4's tableau — each stage z = y + h·a·k, the solution
  // y + Σ h·b·k — without ERKStep's machinery around a step (the reset, the stop time, the interpolation at the
  // output time, the root check): issue 14 measured that machinery at the cost of the four right-hand sides. The
  // same scheme as ERKStep's; its sums round in another order (test_integrator: 1e-13 after 500 steps).
  void fast_step(double t0, double h, std::span<double> y) {
    const auto n = static_cast<std::size_t>(size);
    const auto stage_of = [&](const std::vector<double>& k, double a) {
      for (std::size_t i = 0; i < n; ++i) stage[i] = (h * a) * k[i] + y[i];
    };
    rhs(t0, y, k1);
    stage_of(k1, 0.5);
    rhs(t0 + 0.5 * h, stage, k2);
    stage_of(k2, 0.5);
    rhs(t0 + 0.5 * h, stage, k3);
    stage_of(k3, 1.0);
    rhs(t0 + 1.0 * h, stage, k4);
    for (std::size_t i = 0; i < n; ++i)
      y[i] = (((y[i] + (h * kB1) * k1[i]) + (h * kB2) * k2[i]) + (h * kB2) * k3[i]) + (h * kB1) * k4[i];
  }

  static int f(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->rhs(t, {N_VGetArrayPointer(y), static_cast<size_t>(self->size)},
              {N_VGetArrayPointer(ydot), static_cast<size_t>(self->size)});
    return 0;
  }
  static int g(sunrealtype t, N_Vector y, sunrealtype* gout, void* user) {
    auto* self = static_cast<Impl*>(user);
    gout[0] = self->event(t, {N_VGetArrayPointer(y), static_cast<size_t>(self->size)});
    return 0;
  }
};

FixedStepIntegrator::FixedStepIntegrator(int size, Rhs rhs, Event event) : impl_(std::make_unique<Impl>()) {
  impl_->size = size;
  impl_->rhs = std::move(rhs);
  impl_->event = std::move(event);
  for (auto* v : {&impl_->k1, &impl_->k2, &impl_->k3, &impl_->k4, &impl_->stage})
    v->assign(static_cast<std::size_t>(size), 0.0);
  check(SUNContext_Create(nullptr, &impl_->ctx), "SUNContext_Create");
  impl_->y = N_VNew_Serial(size, impl_->ctx);
  std::fill_n(N_VGetArrayPointer(impl_->y), size, 0.0);
  impl_->mem = ERKStepCreate(&Impl::f, 0.0, impl_->y, impl_->ctx);
  if (impl_->mem == nullptr) throw std::runtime_error("ARKode: ERKStepCreate failed");
  check(ERKStepSetUserData(impl_->mem, impl_.get()), "ERKStepSetUserData");
  ARKodeButcherTable table = classical_rk4(impl_->ctx);
  check(ERKStepSetTable(impl_->mem, table), "ERKStepSetTable");
  ARKodeButcherTable_Free(table);
  if (impl_->event) {
    check(ERKStepRootInit(impl_->mem, 1, &Impl::g), "ERKStepRootInit");
    int direction = -1;  // only positive → non-positive crossings
    check(ERKStepSetRootDirection(impl_->mem, &direction), "ERKStepSetRootDirection");
    check(ERKStepSetNoInactiveRootWarn(impl_->mem), "ERKStepSetNoInactiveRootWarn");
  }
}

FixedStepIntegrator::~FixedStepIntegrator() {
  if (impl_->mem) ERKStepFree(&impl_->mem);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->ctx) SUNContext_Free(&impl_->ctx);
}

FixedStepIntegrator::StepResult FixedStepIntegrator::step(double t0, double h, std::span<double> y) {
  if (static_cast<int>(y.size()) != impl_->size) throw std::invalid_argument("FixedStepIntegrator: state size mismatch");
  // The step by hand; ARKode's again from the same state only when the event function is not positive at its end,
  // where its root finding locates a crossing inside the step (a step that ends above zero has none to report:
  // only positive → non-positive crossings count).
  std::copy(y.begin(), y.end(), N_VGetArrayPointer(impl_->y));
  impl_->fast_step(t0, h, y);
  if (!impl_->event || impl_->event(t0 + h, y) > 0) return {t0 + h, false};
  std::copy_n(N_VGetArrayPointer(impl_->y), impl_->size, y.begin());
  // Each frame restarts from the state handed in, so external changes between frames are honoured and the
  // step is exactly one RK4 step of h (continuing instead lets ARKode shorten steps against the stop time).
  check(ERKStepReset(impl_->mem, t0, impl_->y), "ERKStepReset");
  check(ERKStepSetFixedStep(impl_->mem, h), "ERKStepSetFixedStep");
  const double tout = t0 + h;
  check(ERKStepSetStopTime(impl_->mem, tout), "ERKStepSetStopTime");
  sunrealtype tret = t0;
  const int flag = ERKStepEvolve(impl_->mem, tout, impl_->y, &tret, ARK_NORMAL);
  check(flag, "ERKStepEvolve");
  std::copy_n(N_VGetArrayPointer(impl_->y), impl_->size, y.begin());
  return {tret, flag == ARK_ROOT_RETURN};
}

}  // namespace landsim
