#pragma once
// docs/specification.md §14: the normalised model (6), (12) integrated numerically (core's fixed-step RK4) under a bank
// program — the check that a program really ends on the line, and the trajectories of [S] Figs. 3–6.
#include <vector>

#include "landsim/guidance/bank_program.hpp"
#include "landsim/guidance/min_time_guidance.hpp"

namespace landsim::guidance {

struct TrajectorySample {
  double tau;
  LineState state;
  int bank_sign;  // the program's bank sign over the step that follows
};

// From p.start, each segment in equal steps no longer than max_step (so a switch falls on a step boundary), then
// wings level for hold_after. The last sample is the state at τ_m + hold_after.
std::vector<TrajectorySample> simulate_program(const NormalisedProblem& p, const BankProgram& program, double max_step,
                                               double hold_after = 0.0);

}  // namespace landsim::guidance
