#pragma once
// docs/specification.md §5–§7: the automatic landing of a real autoland's mode sequence — vectoring (heading and
// altitude hold), localizer capture (turn from Zзад, capture law), glideslope capture (when the glideslope comes down
// to the held altitude, once the localizer is captured), glideslope tracking, flare (from the flare height: exponential
// profile, throttle by the law R1…R4 of docs/specification.md §10), touchdown — every transition reported as an event.
// Elevator from the trajectory autopilot (H or Vy mode), aileron from the roll channel, throttle and yaw damper from
// the holds. With a capture path (docs/specification.md §13, the anthropocentric autoland), the glideslope capture is
// the pilot's: it starts where the path starts (Xg, once the localizer is captured) and follows the path onto the
// glideslope.
#include <optional>
#include <string>
#include <vector>

#include "landsim/control/aircraft_design.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/control/lateral_guidance.hpp"
#include "landsim/control/roll_channel.hpp"
#include "landsim/control/trajectory_autopilot.hpp"
#include "landsim/control/turn_coordination.hpp"
#include "landsim/control/vertical_guidance.hpp"

namespace landsim::control {

enum class AutolandMode { kVectoring, kLocalizerCapture, kGlideslopeTrack, kFlare };
const char* to_string(AutolandMode m);

struct AutolandSettings {
  double vectoring_heading = 0;  // ψ, rad (the course is ψ = 0)
  double altitude = 450;         // m, held until the glideslope capture
  double approach_speed = 72;    // m/s, the autothrottle's target until the flare
  double k_sideslip = kTurnCoordination;  // rudder per sideslip, rad/rad: turn coordination (δH = … − k_β β)
  FlareLaw flare;
  std::optional<CapturePath> capture;  // the pilot's glideslope capture; none: from the beam (conventional)
  // The pilot's flare (docs/specification.md §13): the main gear's height over the distance flown from the flare start
  // (x from 0); none: [A]'s exponential from flare.height to flare.touchdown_sink_rate (conventional).
  std::optional<CapturePath> flare_path;
  nav::IlsGeometry ils;
  bool on_localizer = false;     // started on the course: localizer capture from the first step (the deck landing)
  // Issue 17: the altitude hold with the design's height integral (no offset for a load-factor reference error);
  // off by default: docs/autopilot-design.md "The height integral" (the demo's takeover landings flip with it).
  bool height_integral = false;
};

// What the autoland measures at step k (the caller computes it from the state, the air data and the previous
// step's controls).
struct AutolandMeasurement {
  double t;
  State x;
  Eigen::Vector3d ground_velocity;  // Ẋg, Ẏg, Żg
  double airspeed, alpha, beta;     // m/s, rad (fuselage), rad
  double load_factor;               // ny
  double gear_height;               // m
};

struct ModeChange {
  double t;
  AutolandMode from, to;
};

class Autoland {
 public:
  Autoland(const AutopilotDesign& design, const AutolandSettings& settings, const Controls& trim, double ny_trim,
           double frame);
  Controls step(const AutolandMeasurement& m);
  AutolandMode mode() const { return mode_; }
  // A bumpless hand-over to the autoland (the deck landing's, from the ship approach on the line): before its first
  // step it goes on with the roll channel flown until then (the same design and bank law: no jump in the aileron);
  // after it, the controls it gave are aligned to those flown — the autothrottle's integral to the lever
  // (Holds::align_throttle), the pitch loop's to the elevator — and `u` set to them.
  void continue_roll(const RollChannel& flown) { roll_ = flown; }
  void align(const Controls& flown, Controls& u);
  // The transitions since the last call.
  std::vector<ModeChange> take_mode_changes();

 private:
  void enter(AutolandMode next, double t);
  AutolandSettings s_;
  Holds holds_;
  LongitudinalAutopilot pitch_;
  RollChannel roll_;
  LateralGuidance lateral_;
  VerticalGuidance vertical_;
  AutolandMode mode_ = AutolandMode::kVectoring;
  std::optional<double> flare_throttle_;
  bool flare_idle_ = false;  // R4's latch
  double trim_rudder_;
  std::vector<ModeChange> changes_;
};

}  // namespace landsim::control
