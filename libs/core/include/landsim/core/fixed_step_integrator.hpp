#pragma once
// Fixed-frame explicit integration (docs/specification.md §1): classical 4th-order Runge–Kutta at a constant step, no
// error control, so a run is bit-reproducible; an optional event function is located inside the step by SUNDIALS
// ARKode's root finding (used for touchdown, docs/specification.md §1). A step that cannot hold the event is done in
// ARKode ERKStep's arithmetic by hand (its per-step machinery cost as much as the right-hand sides, issue 14); one
// whose end is not above zero is done again by ERKStep itself.
#include <functional>
#include <memory>
#include <span>

namespace landsim {

class FixedStepIntegrator {
 public:
  // ẏ = rhs(t, y); rhs must write every element of ydot.
  using Rhs = std::function<void(double t, std::span<const double> y, std::span<double> ydot)>;
  // Event: g(t, y); a zero crossing from positive to non-positive ends the step there.
  using Event = std::function<double(double t, std::span<const double> y)>;

  struct StepResult {
    double t;           // time reached: t0 + h, or the event time
    bool event = false; // the event function crossed zero inside the step
  };

  FixedStepIntegrator(int size, Rhs rhs, Event event = {});
  ~FixedStepIntegrator();
  FixedStepIntegrator(const FixedStepIntegrator&) = delete;
  FixedStepIntegrator& operator=(const FixedStepIntegrator&) = delete;

  // Advances y (in place) from t0 by one step h. y holds the state at the returned time.
  StepResult step(double t0, double h, std::span<double> y);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace landsim
