#pragma once
// docs/specification.md §13: the desired trajectory the autoland flies in place of its own — the flare law, the flare's
// path and, before the glideslope, the capture path. The anthropocentric one (the modelled pilot's, libs/sim
// desired_trajectory) is solved once per run: by landsim-trajopt for a distributed run, by the in-process runner itself
// (docs/trajopt.md, "desired_trajectory").
#include <optional>

#include "landsim/control/capture_path.hpp"
#include "landsim/control/vertical_guidance.hpp"

namespace landsim::control {

struct DesiredTrajectory {
  FlareLaw flare;                      // AutolandSettings::flare
  std::optional<CapturePath> capture;  // AutolandSettings::capture; none: the capture from the beam (and on the deck)
  std::optional<CapturePath> flare_path;  // AutolandSettings::flare_path; none: [A]'s exponential flare
  bool operator==(const DesiredTrajectory&) const = default;
};

}  // namespace landsim::control
