#pragma once
// docs/specification.md §14, [S] (7)–(10), (13): bring the aircraft from (Z0, ψ0) onto the moving line (Z = 0, ψ = ψ_П)
// in minimum time with |γ| ≤ γ0, checking the along-line displacement x_m ≤ x_r. Headings are taken on the circle: the
// aircraft may turn either way, and arrive on ψ_П + 2πn for any n.
//
// The answer is the fastest of every candidate extremal of the maximum principle with at most three segments,
// each evaluated in closed form (docs/guidance.md, "Why this is the global minimum"):
//   {∓1, ±1}          two turns, the switching heading a root of (25) (bracketed, safeguarded Newton);
//   {u1, 0, u3}       a turn onto ψ = ±π/2, the free leg (23), the final turn from (26) — both free-leg headings,
//                     both turn directions for each turn, with and without one extra full circle;
//   {±1}, {0, ±1}     the degenerate ends of the two above.
#include <limits>

#include "landsim/core/constants.hpp"
#include "landsim/guidance/approach_line.hpp"
#include "landsim/guidance/bank_program.hpp"
#include "landsim/guidance/lateral_model.hpp"

namespace landsim::guidance {

// The problem in physical units.
struct GuidanceProblem {
  double lateral_offset = 0.0;  // Z0, m, right of the line positive
  double heading = 0.0;         // ψ0, rad, air heading relative to the line, right positive
  double along_offset = 0.0;    // X0, m
  double airspeed = 0.0;        // V, m/s (from (2) or (3))
  LineConditions on_line;       // ship and wind resolved on the line, (28), (29)
  double bank_limit = 0.0;      // γ0, rad, 0 < γ0 < π/2
  double along_limit = std::numeric_limits<double>::infinity();  // X_r, m: where the glideslope begins
  double gravity = kGravity;
};

// The problem normalised by (5).
struct NormalisedProblem {
  LineState start;           // (z0, ψ0, x0)
  LateralModel model;        // u_z − w_z, u_x − w_x, tg γ0
  double line_heading = 0;   // ψ_П, with sin ψ_П = −(u_z − w_z) by (3): on the line dz/dτ = 0
  double along_limit = std::numeric_limits<double>::infinity();  // x_r
};

NormalisedProblem normalise(const GuidanceProblem& p);
Normalisation normalisation(const GuidanceProblem& p);

// The global minimum-time program. If no candidate meets x_m ≤ x_r, the fastest one is returned with
// meets_along_limit false ([S]: then "the parameters of the manoeuvre must change"). Throws std::invalid_argument
// when the two-turn search would span more than 400 final headings ψ_П + 2πn (a line hundreds of turn radii away, or
// γ0 near π/2): bounded time for any problem (issue 12).
BankProgram min_time_program(const NormalisedProblem& p);
BankProgram min_time_program(const GuidanceProblem& p);

}  // namespace landsim::guidance
