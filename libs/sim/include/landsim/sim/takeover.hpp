#pragma once
// docs/specification.md §13: the moment the pilot takes over from the automatic controls — at a time, below a main-gear
// height, or when the autoland enters a mode, whichever comes first (scenario key `takeover:`, docs/scenario-file.md).
// A vehicle with a pilot and no automatic controls is flown by him from the start.
#include <optional>

#include "landsim/control/autoland.hpp"

namespace landsim::sim {

struct Takeover {
  std::optional<double> time;         // s
  std::optional<double> gear_height;  // m: when the main gear first comes below it
  std::optional<control::AutolandMode> mode;  // when the autoland first enters it

  bool due(double t, double gear_height_now, std::optional<control::AutolandMode> mode_now) const {
    return (time && t >= *time) || (gear_height && gear_height_now < *gear_height) ||
           (mode && mode_now && *mode_now == *mode);
  }
};

}  // namespace landsim::sim
