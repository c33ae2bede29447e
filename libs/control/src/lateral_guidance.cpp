#include "landsim/control/lateral_guidance.hpp"

#include <algorithm>
#include <cmath>

#include "landsim/control/localizer_turn.hpp"
#include "landsim/control/longitudinal_design.hpp"

namespace landsim::control {

double bank_limit(double height) {
  return std::min(30.0, 0.28 * std::max(height, 15.0) + 2.0) * units::kDeg;
}

double line_capture_bank(double z, double z_rate, double along_rate, double speed, double frequency, double damping,
                         double max_bank) {
  const double look_ahead = 2.0 * damping * speed / frequency, k_track = 2.0 * damping * frequency;
  const double track = std::atan2(z_rate, along_rate);
  const double track_cmd = -std::atan(z / look_ahead);
  const double bank = std::atan(speed * k_track * (track_cmd - track) / kGravity);
  return std::clamp(bank, -max_bank, max_bank);
}

LateralGuidance::LateralGuidance(LateralGuidanceParams p, nav::IlsGeometry ils)
    : p_(p), ils_(ils), mode_(p.start_in_capture ? LateralMode::kCapture : LateralMode::kVectoring) {}

double LateralGuidance::bank_command(const LateralInput& in) {
  if (mode_ == LateralMode::kVectoring) {
    // The wind across the course: ground Ż minus the air velocity's Z component −V sin ψ (ψ positive nose left).
    const double wind_across = in.z_rate + in.airspeed * std::sin(in.heading);
    const double wind_lead =
        p_.crosswind_lead ? crosswind_lead(in.z < 0 ? wind_across : -wind_across, p_.vectoring_heading,
                                         p_.k_wind.value_or(crosswind_lead_gain(p_.vectoring_heading)))
                          : 0.0;
    const bool start = p_.start_on_linear_zone
                           ? std::abs(in.ils.localizer) < ils_.localizer_linear_zone
                           : std::abs(in.z) < turn_start_offset(in.ground_speed, p_.vectoring_heading, wind_lead).total();
    if (start) {
      mode_ = LateralMode::kCapture;
      turn_start_ = in.t;
    }
  }
  if (mode_ == LateralMode::kVectoring)
    return std::clamp(-p_.k_heading * (p_.vectoring_heading - in.heading), -p_.max_bank, p_.max_bank);
  return line_capture_bank(in.z, in.z_rate, in.along_rate, in.ground_speed, p_.capture_frequency, p_.capture_damping,
                           p_.max_bank);
}

}  // namespace landsim::control
