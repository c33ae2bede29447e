#include "landsim/control/trajectory_autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace landsim::control {

LongitudinalAutopilot::LongitudinalAutopilot(const AutopilotDesign& design, double elevator_trim,
                                             double load_factor_ref, double frame, LongitudinalLimits limits)
    : d_(design), elevator_trim_(elevator_trim), ny_ref_(load_factor_ref), frame_(frame), limits_(limits) {}

double LongitudinalAutopilot::elevator(const LongitudinalMeasurement& m, std::optional<double> height_command,
                                       std::optional<double> climb_rate_command, double climb_rate_command_rate) {
  if (height_command.has_value() == climb_rate_command.has_value())
    throw std::invalid_argument("the longitudinal autopilot needs exactly one of a height and a climb-rate command");
  const double height_error = height_command ? *height_command - m.height : 0.0;
  const double vy_free = d_.k_h * height_error + d_.k_h_integral * height_integral_;
  const double vy_cmd = climb_rate_command
                            ? *climb_rate_command
                            : std::clamp(vy_free, -limits_.max_climb_rate, limits_.max_climb_rate);
  const double turn = ny_ref_ / std::cos(std::clamp(m.bank, -1.2, 1.2));
  const double ny_cmd = turn + climb_rate_command_rate / kGravity + d_.k_vy * (vy_cmd - m.climb_rate);
  const double error = ny_cmd - m.load_factor;
  const double up = d_.k_delta_ny * error + d_.k_integral_ny * integral_ - d_.pitch_damper * m.pitch_rate;
  const double a = limits_.elevator_authority;
  const double elevator = std::clamp(elevator_trim_ - up, elevator_trim_ - a, elevator_trim_ + a);
  const bool free = elevator == elevator_trim_ - up;
  if (free) integral_ += error * frame_;  // anti-windup: hold at the limit
  if (height_command) {
    // Engaged once the height is captured (within the band of a command), until the command moves by more than the
    // band: a reference error builds no offset, a step's transient is the P loop's. Held at the limits.
    if (!captured_height_ || std::abs(*height_command - *captured_height_) > limits_.height_integral_band)
      captured_height_.reset();
    if (!captured_height_ && std::abs(height_error) <= limits_.height_integral_band) captured_height_ = *height_command;
    if (captured_height_ && free && vy_cmd == vy_free) height_integral_ += height_error * frame_;
  }
  return elevator;
}

void LongitudinalAutopilot::align_elevator(double given, double flown) {
  if (d_.k_integral_ny != 0.0) integral_ += (given - flown) / d_.k_integral_ny;  // δB = δB0 − (… + kи ∫)
}

}  // namespace landsim::control
