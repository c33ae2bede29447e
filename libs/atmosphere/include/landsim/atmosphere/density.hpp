#pragma once
// Air density (docs/specification.md §1, §2). The seed's law [A] §2: ρ = ρ0·(1 − 2.29·10⁻⁵·h)^4.255 (default), or the
// ISA troposphere ρ = ρ0·(1 − 2.25577·10⁻⁵·h)^4.25588 (ICAO Doc 7488, lapse 6.5 K/km, T0 = 288.15 K), or a constant ρ0
// (for verification: without a density gradient a trimmed descent is an exact equilibrium).
#include <cmath>

#include "landsim/core/constants.hpp"

namespace landsim::atmosphere {

enum class DensityModel { kSeedLaw, kIsa, kConstant };

template <class T>
T density(DensityModel model, const T& height) {
  using std::pow;
  if (model == DensityModel::kConstant) return T(kSeaLevelDensity) + 0.0 * height;
  if (model == DensityModel::kIsa) return kSeaLevelDensity * pow(1.0 - 2.25577e-5 * height, 4.25588);
  return kSeaLevelDensity * pow(1.0 - 2.29e-5 * height, 4.255);
}

}  // namespace landsim::atmosphere
