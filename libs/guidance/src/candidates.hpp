#pragma once
// Internal: the candidate extremals of docs/specification.md §14 ([S] §2.3–§2.5), each for a final right turn (+1); the
//   final
// left turns are the same candidates of the mirrored problem (z, ψ, u_z − w_z, ψ_П → their negatives).
#include <array>
#include <optional>

#include "landsim/guidance/bank_program.hpp"
#include "landsim/guidance/min_time_guidance.hpp"

namespace landsim::guidance::detail {

struct Candidate {
  std::array<Segment, 3> legs{};
  int count = 0;
  double time = 0;  // τ_m
};

NormalisedProblem mirrored(const NormalisedProblem& p);
Candidate mirrored(Candidate c);

// [S] §2.4, §2.5, generalised: a turn of sign first_sign onto the free-leg heading side·π/2 (the first time it
// is reached, plus first_circles full circles), the free leg (23), then the final right turn from side·π/2 onto
// ψ_П (plus final_circles full circles), whose start z_0± is (26). Empty if the free leg would be negative.
std::optional<Candidate> turn_straight_turn(const NormalisedProblem& p, int first_sign, int side, int first_circles,
                                            int final_circles);

// [S] §2.3, generalised: {−1, +1} onto the final heading ψ_П + 2π·final_turn. The switching heading is the largest
// root of (25) with ψ_s ≤ min(ψ0, ψ_f) and ψ_s ≥ lowest_switch, searched downwards over the monotone pieces of
// (25) while the time stays below time_bound. Empty if there is none.
std::optional<Candidate> two_turns(const NormalisedProblem& p, int final_turn, double lowest_switch,
                                   double time_bound);

}  // namespace landsim::guidance::detail
