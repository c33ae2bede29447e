#include "landsim/sim/arbiter.hpp"

namespace landsim::sim {

std::string_view to_string(ControlRole r) { return r == ControlRole::kPilot ? "pilot" : "autopilot"; }

std::optional<ControlRole> control_role(std::string_view name) {
  if (name == "autopilot") return ControlRole::kAutopilot;
  if (name == "pilot") return ControlRole::kPilot;
  return std::nullopt;
}

std::optional<control::AutolandMode> autoland_mode(std::string_view name) {
  for (auto m : {control::AutolandMode::kVectoring, control::AutolandMode::kLocalizerCapture,
                 control::AutolandMode::kGlideslopeTrack, control::AutolandMode::kFlare})
    if (name == control::to_string(m)) return m;
  return std::nullopt;
}

Arbiter::Arbiter(const Vehicle& v) : v_(v) {
  if (v.pilot && !v.autoland && !v.autopilot) {  // nothing else flies it
    engaged_ = ControlRole::kPilot;
    takeover_time_ = 0.0;
  }
}

ControlRole Arbiter::decide(double t, double gear_height, std::optional<control::AutolandMode> mode_before) {
  const bool automatic_flight = v_.autopilot || mode_before;  // on a deck landing: from the hand-over on
  if (engaged_ == ControlRole::kAutopilot && v_.pilot && v_.takeover && automatic_flight &&
      v_.takeover->due(t, gear_height, mode_before)) {
    engaged_ = ControlRole::kPilot;
    takeover_time_ = t;
  }
  return engaged_;
}

}  // namespace landsim::sim
