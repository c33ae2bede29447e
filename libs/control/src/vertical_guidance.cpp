#include "landsim/control/vertical_guidance.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace landsim::control {

VerticalGuidance::VerticalGuidance(double k_h, nav::IlsGeometry ils, FlareLaw flare,
                                   std::optional<CapturePath> capture, std::optional<CapturePath> flare_path)
    : k_h_(k_h), ils_(ils), flare_(flare), capture_(std::move(capture)), flare_path_(std::move(flare_path)),
      mode_(capture_ ? VerticalMode::kCapture : VerticalMode::kGlideslope) {}

double flare_throttle(const FlareLaw& law, double start, double gear_height, double flare_height, double climb_rate,
                      bool& idle_latched) {
  switch (law.thrust) {
    case FlareThrust::kR1: return start * std::clamp(gear_height / flare_height, 0.0, 1.0);
    case FlareThrust::kR2: return start;
    case FlareThrust::kR3: return 0.0;
    case FlareThrust::kR4:
      idle_latched = idle_latched || climb_rate > 0.0;
      return idle_latched ? 0.0 : start;
  }
  return start;
}

double VerticalGuidance::climb_rate_command(const VerticalInput& in) {
  if (mode_ == VerticalMode::kCapture && in.x >= capture_->end()) {
    mode_ = VerticalMode::kGlideslope;
    command_rate_ = 0.0;
  }
  if (mode_ == VerticalMode::kCapture) {  // docs/specification.md §13: the pilot's capture path, in the flare profile's form
    const CapturePath::Point p = capture_->at(in.x);
    command_rate_ = p.curvature * in.ground_speed * in.ground_speed;  // d²H_path/dt² at constant Ẋg
    return p.slope * in.ground_speed + k_h_ * (p.height - in.height);
  }
  if (mode_ == VerticalMode::kGlideslope && in.gear_height <= flare_.height) {
    mode_ = VerticalMode::kFlare;
    flare_start_ = in.t;
    h_f_ = in.gear_height;
    x_f_ = in.x;
    const double sink = std::max(-in.climb_rate, flare_.touchdown_sink_rate + 0.5);
    h_c_ = flare_.touchdown_sink_rate * h_f_ / (sink - flare_.touchdown_sink_rate);
    tau_ = (h_f_ + h_c_) / sink;
  }
  if (mode_ == VerticalMode::kGlideslope) {
    const double range = ils_.glideslope_x - in.x;
    const double height_error = -range * std::tan(in.ils.glideslope);
    return -in.ground_speed * std::tan(ils_.glideslope_angle) + k_h_ * height_error;
  }
  if (flare_path_) {  // docs/specification.md §13: the pilot's own flare, in the capture path's form
    const CapturePath::Point p = flare_path_->at(in.x - x_f_);
    command_rate_ = p.curvature * in.ground_speed * in.ground_speed;
    return p.slope * in.ground_speed + k_h_ * (p.height - in.gear_height);
  }
  const double s = (in.t - *flare_start_) / tau_;
  const double h_cmd = (h_f_ + h_c_) * std::exp(-s) - h_c_;
  const double h_cmd_rate = -(h_f_ + h_c_) / tau_ * std::exp(-s);
  command_rate_ = (h_f_ + h_c_) / (tau_ * tau_) * std::exp(-s);
  return h_cmd_rate + k_h_ * (h_cmd - in.gear_height);
}

}  // namespace landsim::control
