#include "landsim/control/autoland.hpp"

#include <algorithm>
#include <cmath>

#include "landsim/control/turn_coordination.hpp"

namespace landsim::control {

const char* to_string(AutolandMode m) {
  switch (m) {
    case AutolandMode::kVectoring: return "vectoring";
    case AutolandMode::kLocalizerCapture: return "localizer_capture";
    case AutolandMode::kGlideslopeTrack: return "glideslope";
    case AutolandMode::kFlare: return "flare";
  }
  return "?";
}

namespace {
// The design as this autoland flies it: without the height integral unless asked.
AutopilotDesign as_flown(AutopilotDesign d, const AutolandSettings& s) {
  if (!s.height_integral) d.k_h_integral = 0;
  return d;
}
HoldTargets speed_and_yaw_damper(double speed) {
  HoldTargets t;
  t.airspeed = speed;
  t.lateral = true;
  return t;
}
LateralGuidanceParams lateral_params(const AutolandSettings& s) {
  LateralGuidanceParams p;
  p.vectoring_heading = s.vectoring_heading;
  p.start_in_capture = s.on_localizer;
  return p;
}
}  // namespace

Autoland::Autoland(const AutopilotDesign& design, const AutolandSettings& settings, const Controls& trim,
                   double ny_trim, double frame)
    : s_(settings),
      holds_(speed_and_yaw_damper(settings.approach_speed), {}, {}, trim, frame),
      pitch_(as_flown(design, settings), trim[kElevator], ny_trim, frame),
      roll_(design.roll, trim[kAileron], frame),
      lateral_(lateral_params(settings), settings.ils),
      vertical_(design.k_h, settings.ils, settings.flare, settings.capture, settings.flare_path),
      trim_rudder_(trim[kRudder]) {}

void Autoland::align(const Controls& flown, Controls& u) {
  holds_.align_throttle(flown[kThrottle]);
  pitch_.align_elevator(u[kElevator], flown[kElevator]);
  u[kThrottle] = flown[kThrottle], u[kElevator] = flown[kElevator];
}

void Autoland::enter(AutolandMode next, double t) {
  changes_.push_back({t, mode_, next});
  mode_ = next;
}

std::vector<ModeChange> Autoland::take_mode_changes() {
  std::vector<ModeChange> c;
  c.swap(changes_);
  return c;
}

Controls Autoland::step(const AutolandMeasurement& m) {
  const State& x = m.x;
  const Eigen::Vector3d& v = m.ground_velocity;
  const nav::IlsDeviation dev = nav::ils_deviation({x[kXg], x[kYg], x[kZg]}, s_.ils);
  const double ground_speed = std::hypot(v.x(), v.z());
  const double limit = bank_limit(m.gear_height);  // docs/specification.md §7 F(H)
  const double bank_cmd =
      std::clamp(lateral_.bank_command({m.t, x[kPsi], dev.z, nav::received_z_rate(v.x(), v.z(), s_.ils), v.x(),
                                        ground_speed, m.airspeed, dev}),
                 -limit, limit);  // Z from the received course (docs/specification.md §3, [Z])
  if (mode_ == AutolandMode::kVectoring && lateral_.mode() == LateralMode::kCapture)
    enter(AutolandMode::kLocalizerCapture, m.t);
  // The glideslope is captured from below once the localizer is in its linear zone: when the beam comes down to
  // the aircraft, or (docs/specification.md §13) where the pilot's capture path begins.
  const bool capture_due = s_.capture ? x[kXg] >= s_.capture->start() : dev.glideslope >= 0.0;
  if (mode_ == AutolandMode::kLocalizerCapture && std::abs(dev.localizer) < s_.ils.localizer_linear_zone &&
      capture_due)
    enter(AutolandMode::kGlideslopeTrack, m.t);

  Controls u = holds_.step({x, m.airspeed, m.alpha, v.y()});
  const LongitudinalMeasurement lm{x[kYg], v.y(), m.load_factor, x[kWz], x[kGamma]};
  if (mode_ == AutolandMode::kVectoring || mode_ == AutolandMode::kLocalizerCapture) {
    u[kElevator] = pitch_.elevator(lm, s_.altitude);
  } else {
    const double vy_cmd = vertical_.climb_rate_command(
        {m.t, x[kXg], v.x(), x[kYg], m.gear_height, v.y(), dev});
    if (mode_ == AutolandMode::kGlideslopeTrack && vertical_.mode() == VerticalMode::kFlare)
      enter(AutolandMode::kFlare, m.t);
    if (mode_ == AutolandMode::kFlare) {  // docs/specification.md §10: the flare thrust law, from the throttle at the flare start
      if (!flare_throttle_) flare_throttle_ = u[kThrottle];
      u[kThrottle] = flare_throttle(s_.flare, *flare_throttle_, m.gear_height, s_.flare.height, v.y(), flare_idle_);
    }
    u[kElevator] = pitch_.elevator(lm, std::nullopt, vy_cmd, vertical_.climb_rate_command_rate());
  }
  u[kAileron] = roll_.aileron(bank_cmd, x[kGamma], x[kWx]);
  u[kRudder] = coordinated_rudder(u[kRudder], m.beta, trim_rudder_, s_.k_sideslip);
  return u;
}

}  // namespace landsim::control
