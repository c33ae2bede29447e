// docs/specification.md §14, [S] §2.4–§2.5: {u1, 0, +1} — a turn onto ψ = ±π/2, the free leg (21)–(23), the final turn.
#include <cmath>
#include <numbers>

#include "candidates.hpp"

namespace landsim::guidance::detail {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
// The turn in [0, 2π) that brings a heading onto another one modulo 2π.
double turn_onto(double angle) { return angle - kTwoPi * std::floor(angle / kTwoPi); }
}  // namespace

NormalisedProblem mirrored(const NormalisedProblem& p) {
  NormalisedProblem q = p;
  q.start.z = -p.start.z;
  q.start.psi = -p.start.psi;
  q.model.drift_across = -p.model.drift_across;
  q.line_heading = -p.line_heading;
  return q;
}

Candidate mirrored(Candidate c) {
  for (Segment& s : c.legs) s.bank_sign = -s.bank_sign;
  return c;
}

std::optional<Candidate> turn_straight_turn(const NormalisedProblem& p, int first_sign, int side, int first_circles,
                                            int final_circles) {
  const LateralModel& m = p.model;
  const double free_heading = side * std::numbers::pi / 2;
  const double final_turn = turn_onto(p.line_heading - free_heading) + kTwoPi * final_circles;
  const double first_turn = turn_onto(first_sign * (free_heading - p.start.psi)) + kTwoPi * first_circles;
  // (26): z_0± where the final turn must begin, (18) back from the line; (18): z_∓0 where the first turn ends.
  const double turn_on = -turn_lateral_change(free_heading, free_heading + final_turn, +1, m);
  const double turn_off =
      p.start.z + turn_lateral_change(p.start.psi, p.start.psi + first_sign * first_turn, first_sign, m);
  // (23): the free leg at ψ = side·π/2 runs at dz/dτ = side + u_z − w_z (never zero: |u_z − w_z| < 1).
  const double free = (turn_on - turn_off) / (side + m.drift_across);
  if (free < -1e-12) return std::nullopt;
  Candidate c;
  c.legs = {Segment{first_sign, first_turn / m.turn_rate}, Segment{0, std::max(free, 0.0)},
            Segment{+1, final_turn / m.turn_rate}};
  c.count = 3;
  c.time = c.legs[0].duration + c.legs[1].duration + c.legs[2].duration;
  return c;
}

}  // namespace landsim::guidance::detail
