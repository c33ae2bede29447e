// docs/specification.md §14: numerical integration of (6), (12) under a program.
#include "landsim/guidance/program_simulation.hpp"

#include <cmath>

#include "landsim/core/fixed_step_integrator.hpp"

namespace landsim::guidance {

std::vector<TrajectorySample> simulate_program(const NormalisedProblem& p, const BankProgram& program, double max_step,
                                               double hold_after) {
  int bank = 0;
  FixedStepIntegrator rk4(3, [&](double, std::span<const double> y, std::span<double> dy) {
    const LineState r = rate({y[0], y[1], y[2]}, bank, p.model);
    dy[0] = r.z;
    dy[1] = r.psi;
    dy[2] = r.x;
  });
  std::array<double, 3> y{p.start.z, p.start.psi, p.start.x};
  std::vector<TrajectorySample> out;
  double tau = 0;
  const auto fly = [&](int sign, double duration) {
    if (duration <= 0) return;
    bank = sign;
    const int steps = std::max(1, static_cast<int>(std::ceil(duration / max_step)));
    const double h = duration / steps;
    for (int i = 0; i < steps; ++i) {
      out.push_back({tau, {y[0], y[1], y[2]}, sign});
      rk4.step(tau, h, y);
      tau += h;
    }
  };
  for (int i = 0; i < program.segment_count; ++i) fly(program.segments[i].bank_sign, program.segments[i].duration);
  fly(0, hold_after);
  out.push_back({tau, {y[0], y[1], y[2]}, 0});
  return out;
}

}  // namespace landsim::guidance
