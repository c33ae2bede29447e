#pragma once
// docs/specification.md §15: the touchdown tolerances, configurable per scenario (`tolerances:`); the defaults and
// their sources are in docs/touchdown.md.
#include "landsim/core/units.hpp"

namespace landsim::sim {

struct TouchdownTolerances {
  double threshold_x = -300.0;                 // Xg of the runway threshold, m (aim point at 0)
  double min_past_threshold = 61.0;            // m: FAA AC 120-28D, not before 200 ft past the threshold …
  double max_past_threshold = 823.0;           // m: … nor beyond 2700 ft
  double max_lateral = 15.0;                   // |Z|, m: outboard main gear within 70 ft (21.3 m) of the centreline
  double max_sink = 3.05;                      // m/s: the structural limit descent velocity, 10 ft/s (14 CFR 25.473)
  double min_pitch = 0.0;                      // rad: main gear first
  double max_pitch = 11.0 * units::kDeg;       // rad: below the 747's tail-strike attitude (docs/touchdown.md)
  double max_bank = 6.2 * units::kDeg;         // rad: docs/specification.md §7's F(H) at 15 m
  double max_heading_error = 5.0 * units::kDeg;  // rad: the crab left at touchdown
};

}  // namespace landsim::sim
