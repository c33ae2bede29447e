#pragma once
// docs/specification.md §5 (the loops flying the nonlinear plant): the vertical guidance that feeds the trajectory
// autopilot's Vy loop — glideslope tracking (Vy command from the glideslope deviation εr, with the glideslope's own
// descent rate as feedforward) and the flare (following an exponential height profile down to touchdown); before the
// glideslope, when given one, the anthropocentric capture path of docs/specification.md §13 (capture_path.hpp):
//   capture: Vy_cmd = (dH_path/dXg)·Ẋg + k_H (H_path(Xg) − H), until Xg reaches the path's end.
//   glideslope: Vy_cmd = −V_x tg θгл + k_H ΔH,  ΔH = −d_GS tg εr   (d_GS the range to the glideslope antenna)
//   flare, from the gear height H_f at t_f: H_cmd(t) = (H_f + H_c) e^{−(t − t_f)/τ} − H_c, with τ = (H_f + H_c)/|Vy_f|
//   (the profile starts tangent to the path flown) and H_c = v_td H_f / (|Vy_f| − v_td) (it reaches the ground at the
//   sink rate v_td); Vy_cmd = dH_cmd/dt + k_H (H_cmd − H).
//   flare along a given path (docs/specification.md §13: the pilot's own flare, over the distance s = Xg − Xg_f flown
//   from its start): Vy_cmd = (dH_path/ds)·Ẋg + k_H (H_path(s) − H), the path held at its end.
#include <optional>

#include "landsim/control/capture_path.hpp"
#include "landsim/nav/ils.hpp"

namespace landsim::control {

enum class VerticalMode { kCapture, kGlideslope, kFlare };

// docs/specification.md §10, [A] §3: the thrust in the flare. R1 throttle proportional to height (from its flare-start
// value down to idle on the ground), R2 held at its flare-start value, R3 idle, R4 held until the flight-path angle
// becomes positive, then idle.
enum class FlareThrust { kR1, kR2, kR3, kR4 };

struct FlareLaw {
  double height = 15.0;             // m of main-gear height where the flare starts
  double touchdown_sink_rate = 0.6;  // m/s the profile reaches the ground with
  FlareThrust thrust = FlareThrust::kR2;
  bool operator==(const FlareLaw&) const = default;
};

// The throttle of the flare law: flare_start_throttle at the flare height, idle 0.
double flare_throttle(const FlareLaw& law, double flare_start_throttle, double gear_height, double flare_height,
                      double climb_rate, bool& idle_latched);

struct VerticalInput {
  double t;             // s
  double x;             // Xg, m
  double ground_speed;  // Ẋg, m/s (positive towards the runway)
  double height;        // Yg of the ILS antenna (the centre of mass), m
  double gear_height;   // main gear above the runway, m
  double climb_rate;    // Ẏg, m/s
  nav::IlsDeviation ils;
};

class VerticalGuidance {
 public:
  // With a capture path, the guidance starts on it (kCapture) and goes to the glideslope at its end; with a flare
  // path, the flare follows it from where the gear reaches flare.height.
  VerticalGuidance(double k_h, nav::IlsGeometry ils, FlareLaw flare, std::optional<CapturePath> capture = std::nullopt,
                   std::optional<CapturePath> flare_path = std::nullopt);
  // The climb-rate command for the Vy loop; switches to the flare when the gear height reaches the flare height.
  double climb_rate_command(const VerticalInput& in);
  // The rate of the last command's profile part (d²H_cmd/dt² on the capture path and in the flare, 0 on the
  // glideslope): the feedforward
  // of the Vy loop.
  double climb_rate_command_rate() const { return command_rate_; }
  VerticalMode mode() const { return mode_; }
  std::optional<double> flare_start() const { return flare_start_; }

 private:
  double k_h_;
  nav::IlsGeometry ils_;
  FlareLaw flare_;
  std::optional<CapturePath> capture_;
  std::optional<CapturePath> flare_path_;
  VerticalMode mode_ = VerticalMode::kGlideslope;
  std::optional<double> flare_start_;
  double tau_ = 0, h_c_ = 0, h_f_ = 0, x_f_ = 0, command_rate_ = 0;
};

}  // namespace landsim::control
