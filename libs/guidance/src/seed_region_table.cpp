// docs/specification.md §14, [S] Table 1, (24), (27), §2.3–§2.5.
#include "landsim/guidance/seed_region_table.hpp"

#include <cmath>
#include <numbers>

#include "candidates.hpp"

namespace landsim::guidance {

namespace {
constexpr double kHalfPi = std::numbers::pi / 2;

BankProgram build(const NormalisedProblem& p, const std::optional<detail::Candidate>& c, bool mirror) {
  if (!c) return {};
  const detail::Candidate d = mirror ? detail::mirrored(*c) : *c;
  return make_program(p.start, d.legs, d.count, p.model, p.along_limit);
}
}  // namespace

SeedBoundaries seed_boundaries(const NormalisedProblem& p, double psi0) {
  const double c = p.model.drift_across, k = p.model.turn_rate, h = p.line_heading;
  // (24), read from (18): z0 = ±[(cos ψ_П − cos ψ0) − (u_z − w_z)(ψ_П − ψ0)]/tg γ0 (printed with + on the drift).
  const double single = ((std::cos(h) - std::cos(psi0)) - c * (h - psi0)) / k;
  // (27): z0 = ±(cos ψ_П + cos ψ0)/tg γ0 ∓ (u_z − w_z)(±π + ψ_П + ψ0)/tg γ0.
  const double minus_plus = ((std::cos(h) + std::cos(psi0)) - c * (std::numbers::pi + h + psi0)) / k;
  const double plus_minus = -((std::cos(h) + std::cos(psi0)) - c * (-std::numbers::pi + h + psi0)) / k;
  return {single, -single, minus_plus, plus_minus};
}

SeedRegion seed_region(const NormalisedProblem& p) {
  const double psi0 = wrapped_heading(p.start.psi), z0 = p.start.z, h = p.line_heading;
  const SeedBoundaries b = seed_boundaries(p, psi0);
  if (psi0 > -kHalfPi && psi0 < std::numbers::pi && z0 > b.minus_plus) return SeedRegion::minus_free_plus;
  if (psi0 < kHalfPi && z0 < b.plus_minus) return SeedRegion::plus_free_minus;
  if (psi0 < -kHalfPi && z0 > b.single_plus) return SeedRegion::plus_free_plus;
  if (psi0 > kHalfPi && psi0 < std::numbers::pi && z0 < b.single_minus) return SeedRegion::minus_free_minus;
  if (psi0 > h && psi0 < std::numbers::pi && z0 > b.single_minus && z0 < b.minus_plus) return SeedRegion::minus_plus;
  if (psi0 >= -kHalfPi && psi0 <= h && z0 > b.single_plus && z0 < b.minus_plus) return SeedRegion::minus_plus;
  if (psi0 >= h && psi0 <= kHalfPi && z0 >= b.plus_minus && z0 < b.single_minus) return SeedRegion::plus_minus;
  if (psi0 < h && z0 >= b.plus_minus && z0 < b.single_plus) return SeedRegion::plus_minus;
  return SeedRegion::none;
}

std::string region_name(SeedRegion r) {
  switch (r) {
    case SeedRegion::minus_plus: return "Omega-+";
    case SeedRegion::plus_minus: return "Omega+-";
    case SeedRegion::minus_free_plus: return "Omega-0+";
    case SeedRegion::plus_free_minus: return "Omega+0-";
    case SeedRegion::plus_free_plus: return "Omega+0+";
    case SeedRegion::minus_free_minus: return "Omega-0-";
    case SeedRegion::none: break;
  }
  return "none";
}

BankProgram seed_program(const NormalisedProblem& problem) {
  NormalisedProblem p = problem;
  p.start.psi = wrapped_heading(problem.start.psi);
  const NormalisedProblem m = detail::mirrored(p);
  const double inf = std::numeric_limits<double>::infinity();
  // The final left turns are built on the mirrored problem: there a left turn is a right one, ψ = +π/2 is −π/2.
  switch (seed_region(p)) {
    case SeedRegion::minus_plus: return build(p, detail::two_turns(p, 0, -kHalfPi, inf), false);  // ψ−+ ≥ −π/2
    case SeedRegion::plus_minus: return build(p, detail::two_turns(m, 0, -kHalfPi, inf), true);   // ψ+− ≤ π/2
    case SeedRegion::minus_free_plus: return build(p, detail::turn_straight_turn(p, -1, -1, 0, 0), false);
    case SeedRegion::plus_free_plus: return build(p, detail::turn_straight_turn(p, +1, -1, 0, 0), false);
    case SeedRegion::plus_free_minus: return build(p, detail::turn_straight_turn(m, -1, -1, 0, 0), true);
    case SeedRegion::minus_free_minus: return build(p, detail::turn_straight_turn(m, +1, -1, 0, 0), true);
    case SeedRegion::none: break;
  }
  return {};
}

}  // namespace landsim::guidance
