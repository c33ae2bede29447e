// docs/specification.md §14, [S] §2.3: {−1, +1} — the switching heading from (25), a 1-D root.
#include <cmath>
#include <numbers>

#include "candidates.hpp"
#include "monotone_root.hpp"

namespace landsim::guidance::detail {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
// The largest heading below `below` where (25) has a stationary point: sin ψ = −(u_z − w_z), i.e.
// ψ = ψ_П or π − ψ_П modulo 2π.
double stationary_below(double below, double line_heading) {
  const auto largest = [&](double base) {
    double s = base + kTwoPi * (std::ceil((below - base) / kTwoPi) - 1);
    if (s >= below - 1e-12) s -= kTwoPi;
    return s;
  };
  return std::max(largest(line_heading), largest(std::numbers::pi - line_heading));
}
}  // namespace

std::optional<Candidate> two_turns(const NormalisedProblem& p, int final_turn, double lowest_switch,
                                   double time_bound) {
  const double k = p.model.turn_rate, c = p.model.drift_across;
  const double psi0 = p.start.psi, z0 = p.start.z;
  const double final_heading = p.line_heading + kTwoPi * final_turn;
  // (25) for {−1, +1}: z0 − [cos ψ0 − 2 cos ψs + cos ψ_f − c (ψ0 − 2ψs + ψ_f)]/tg γ0 = 0; its slope in ψs.
  const double fixed = std::cos(psi0) + std::cos(final_heading) - c * (psi0 + final_heading);
  const auto miss = [&](double s) { return z0 - (fixed - 2 * std::cos(s) + 2 * c * s) / k; };
  const auto slope = [&](double s) { return -2 * (std::sin(s) + c) / k; };
  // τ_m = (ψ0 − ψs + ψ_f − ψs)/tg γ0 falls as ψs rises: the largest root is this final heading's best.
  const double top = std::min(psi0, final_heading);
  const double lowest = std::max(lowest_switch, 0.5 * (psi0 + final_heading - k * time_bound));
  if (top < lowest) return std::nullopt;
  double b = top, fb = miss(b);
  for (int piece = 0; piece < 16; ++piece) {
    const double a = std::max(stationary_below(b, p.line_heading), lowest);
    const double fa = miss(a);
    if (fb == 0 || fa == 0 || (fa < 0) != (fb < 0)) {
      const double s = monotone_root(miss, slope, a, b, fa, fb);
      Candidate cand;
      cand.legs = {Segment{-1, (psi0 - s) / k}, Segment{+1, (final_heading - s) / k}, Segment{}};
      cand.count = 2;
      cand.time = cand.legs[0].duration + cand.legs[1].duration;
      return cand;
    }
    if (a <= lowest) break;
    b = a;
    fb = fa;
  }
  return std::nullopt;
}

}  // namespace landsim::guidance::detail
