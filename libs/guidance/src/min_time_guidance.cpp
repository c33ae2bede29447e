// docs/specification.md §14: the global minimum-time program — every candidate of candidates.hpp, both final turn
// directions, the fastest that meets x_m ≤ x_r (13).
#include "landsim/guidance/min_time_guidance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "candidates.hpp"

namespace landsim::guidance {

namespace {

using detail::Candidate;
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr int kMaxCandidates = 48;
constexpr int kMaxFinalHeadings = 400;  // ψ_П + 2πn of the two-turn search: ~1 ms each

struct CandidateList {
  std::array<Candidate, kMaxCandidates> items;
  int size = 0;
  double best = std::numeric_limits<double>::infinity();
  void add(const Candidate& c) {
    if (size == kMaxCandidates) return;
    items[size++] = c;
    best = std::min(best, c.time);
  }
};

// {u1, 0, ±1} (§2.4, §2.5): both free-leg headings, both first-turn directions, up to one extra circle in each turn.
void add_turn_straight_turn(const NormalisedProblem& q, bool mirror, CandidateList& out) {
  for (int side : {-1, +1})
    for (int first_sign : {-1, +1})
      for (int first_circles : {0, 1})
        for (int final_circles : {0, 1})
          if (auto c = detail::turn_straight_turn(q, first_sign, side, first_circles, final_circles))
            out.add(mirror ? detail::mirrored(*c) : *c);
}

// {∓1, ±1} (§2.3) onto every final heading ψ_П + 2πn reachable faster than the best so far.
void add_two_turns(const NormalisedProblem& q, bool mirror, CandidateList& out) {
  const double k = q.model.turn_rate;
  // Without a bound yet, look two circles either way beyond the nearest final heading.
  const double bound = std::isfinite(out.best) ? out.best : (std::abs(q.start.psi - q.line_heading) + 4 * kTwoPi) / k;
  // τ_m ≥ |ψ_f − ψ0|/tg γ0.
  const double lo = std::ceil((q.start.psi - q.line_heading - k * bound) / kTwoPi);
  const double hi = std::floor((q.start.psi - q.line_heading + k * bound) / kTwoPi);
  // A bounded search (issue 12: near γ0 = π/2, or far from the line, the final headings number millions): refused
  // rather than searched for minutes.
  if (!(hi - lo <= kMaxFinalHeadings))
    throw std::invalid_argument("guidance: more than " + std::to_string(kMaxFinalHeadings) +
                                " final headings to search (the line too far for the turn rate, or the bank too close "
                                "to 90 deg)");
  const int n_lo = static_cast<int>(lo);
  const int n_hi = static_cast<int>(hi);
  for (int n = n_lo; n <= n_hi; ++n) {
    const double limit = std::isfinite(out.best) ? out.best : bound;
    if (auto c = detail::two_turns(q, n, -std::numeric_limits<double>::infinity(), limit))
      out.add(mirror ? detail::mirrored(*c) : *c);
  }
}

}  // namespace

Normalisation normalisation(const GuidanceProblem& p) { return {p.airspeed, p.gravity}; }

NormalisedProblem normalise(const GuidanceProblem& p) {
  if (!(p.airspeed > 0)) throw std::invalid_argument("guidance: airspeed must be positive");
  if (!(p.bank_limit > 0 && p.bank_limit < std::numbers::pi / 2))
    throw std::invalid_argument("guidance: bank limit must be in (0, pi/2)");
  const Normalisation s = normalisation(p);
  NormalisedProblem q;
  q.start = {p.lateral_offset / s.length_scale(), p.heading, p.along_offset / s.length_scale()};
  q.model.drift_across = (p.on_line.wind_across - p.on_line.ship_across) / p.airspeed;
  q.model.drift_along = (p.on_line.wind_along - p.on_line.ship_along) / p.airspeed;
  q.model.turn_rate = std::tan(p.bank_limit);
  if (!(std::abs(q.model.drift_across) < 1))
    throw std::invalid_argument("guidance: the crosswind relative to the ship exceeds the airspeed");
  q.line_heading = std::asin(-q.model.drift_across);  // (3)
  q.along_limit = p.along_limit / s.length_scale();
  return q;
}

BankProgram min_time_program(const NormalisedProblem& p) {
  CandidateList list;
  const NormalisedProblem m = detail::mirrored(p);
  add_turn_straight_turn(p, false, list);
  add_turn_straight_turn(m, true, list);
  add_two_turns(p, false, list);
  add_two_turns(m, true, list);
  if (list.size == 0) return {};
  auto* begin = list.items.begin();
  auto* end = begin + list.size;
  std::sort(begin, end, [](const Candidate& a, const Candidate& b) { return a.time < b.time; });
  BankProgram fastest;
  for (auto* c = begin; c != end; ++c) {
    BankProgram b = make_program(p.start, c->legs, c->count, p.model, p.along_limit);
    if (c == begin) fastest = b;
    if (b.meets_along_limit) return b;
  }
  return fastest;
}

BankProgram min_time_program(const GuidanceProblem& p) { return min_time_program(normalise(p)); }

}  // namespace landsim::guidance
