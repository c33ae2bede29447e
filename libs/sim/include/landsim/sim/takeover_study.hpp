#pragma once
// docs/specification.md §13: the takeover study — for every autoland variant of a scenario (each vehicle with a pilot),
// the pilot takes over at points all along the approach; the transient is the largest elevator and height difference
// from that variant's own automatic landing (the same vehicle flown without a takeover) over the following seconds, and
// the touchdown is judged (docs/specification.md §15). docs/pilot-landing.md has the study of
// deploy/scenarios/takeover_study.yaml.
#include <string>
#include <vector>

#include "landsim/sim/runner.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

namespace landsim::sim {

struct TakeoverPoint {
  std::string name;  // e.g. "glideslope capture", "150 m", "mid-flare 8 m"
  Takeover when;
  bool regulator = false;  // the pilot flies the §11 regulator from a takeover above his floor (capture: regulator)
};

struct TakeoverOutcome {
  std::string variant, point;
  bool took_over = false;
  double time = 0, gear_height = 0;      // at the takeover
  double max_elevator_difference = 0;    // rad, over the window, against the automatic landing
  double max_height_difference = 0;      // m
  EndReason end = EndReason::kEndTime;
  TouchdownReport touchdown;             // when end is kTouchdown
};

// The points of the study: the glideslope capture (with the compensatory pilot, and with the §11 regulator: issue 17),
// on the glideslope at 150 and 60 m, at each variant's flare start (the autoland's), at the pilot's own flare height,
// and in the flare at 10 and 5 m.
std::vector<TakeoverPoint> standard_takeover_points(double pilot_flare_height);

// Every vehicle with a pilot and an autoland is a variant; window in s.
std::vector<TakeoverOutcome> takeover_study(const Scenario& s, const std::vector<TakeoverPoint>& points,
                                            double window = 10.0);

}  // namespace landsim::sim
