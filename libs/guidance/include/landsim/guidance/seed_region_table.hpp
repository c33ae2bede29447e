#pragma once
// docs/specification.md §14, [S] §2.6, Table 1: the seed's regions of initial states on the phase plane (z0, ψ0), ψ0 in
// (−π, π], bounded by the single-turn lines Γ± (24) and the lines Γ∓± (27), and the program each region prescribes,
// built as [S] §2.3–§2.5 build it (no wrap of the heading: the turns the seed draws). Kept to show where the
// table is slower than the global minimum (docs/guidance.md).
#include <string>

#include "landsim/guidance/bank_program.hpp"
#include "landsim/guidance/min_time_guidance.hpp"

namespace landsim::guidance {

enum class SeedRegion { minus_plus, plus_minus, minus_free_plus, plus_free_minus, plus_free_plus, minus_free_minus, none };

// The boundary lines at ψ0 (normalised z).
struct SeedBoundaries {
  double single_plus;   // z_+(ψ0), Γ+: one right turn reaches the line. (24) with its first sign corrected
  double single_minus;  // z_−(ψ0), Γ−: one left turn
  double minus_plus;    // z_−+(ψ0), Γ−+ (27): {−1, +1} switching on ψ = −π/2
  double plus_minus;    // z_+−(ψ0), Γ+− (27): {+1, −1} switching on ψ = +π/2
};

SeedBoundaries seed_boundaries(const NormalisedProblem& p, double psi0);
// Table 1 with ψ0 wrapped to (−π, π]; none on the few boundary states the table leaves out.
SeedRegion seed_region(const NormalisedProblem& p);
std::string region_name(SeedRegion r);  // "Omega-+", …
// The program of the region; found == false when the table's construction has no solution there.
BankProgram seed_program(const NormalisedProblem& p);

}  // namespace landsim::guidance
