#pragma once
// SI inside (docs/specification.md §0); these factors convert the edges (files, reports) exactly once.
#include <numbers>

namespace landsim::units {

inline constexpr double kDeg = std::numbers::pi / 180.0;      // rad per degree
inline constexpr double kFoot = 0.3048;                        // m per ft (exact)
inline constexpr double kSquareFoot = kFoot * kFoot;           // m² per ft²
inline constexpr double kPoundMass = 0.45359237;               // kg per lb (exact)
inline constexpr double kPoundForce = 4.4482216152605;         // N per lbf (exact)
inline constexpr double kSlug = kPoundForce / kFoot;           // kg per slug
inline constexpr double kSlugFoot2 = kSlug * kSquareFoot;      // kg·m² per slug·ft²
inline constexpr double kKnot = 1852.0 / 3600.0;               // m/s per kt (exact)

}  // namespace landsim::units
