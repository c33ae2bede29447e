#pragma once
// docs/specification.md §5, [L] Fig. 3–5: the longitudinal trajectory autopilot flying the nonlinear aircraft — nested
// loops H → Vy → ny with the one astatic (PI) regulator in the ny loop and the pitch damper, every gain from
// design_autopilot (libs/control/aircraft_design). Discrete time at the frame rate.
//   Vy_cmd = clamp(k_H (H_cmd − H) + k_HI ∫(H_cmd − H), ±max_climb_rate)   (H mode; or Vy_cmd given: Vy mode)
//            the height integral (issue 17) runs from when the height is first within height_integral_band of the
//            command (captured) while the command stays within the band of that one, and not while the climb rate
//            or the elevator is at its limit: a step's transient stays the P loop's of [L] (64);
//   ny_cmd = ny_ref / cos γ + V̇y_cmd / g + k_Vy (Vy_cmd − Vy)   (1/cos γ: the lift a banked turn needs)
//   (V̇y_cmd: the command's own rate, a feedforward
//                                                            the flare profile supplies; 0 otherwise)
//   δ↑ = kΔny (ny_cmd − ny) + kи ∫(ny_cmd − ny) dt − μωz ωz     (δ↑ = −δB, the nose-up elevator; [L] (3), (22))
//   δB = δB0 − δ↑, limited to the autopilot's authority; the integral stops while the elevator is at its limit.
#include <optional>

#include "landsim/control/aircraft_design.hpp"

namespace landsim::control {

struct LongitudinalLimits {
  double max_climb_rate = 5.0;     // m/s
  double elevator_authority = 0.35;  // rad, ± about δB0
  double height_integral_band = 1.0;  // m: the height is captured within this of the command (the integral runs)
};

struct LongitudinalMeasurement {
  double height;       // H, m
  double climb_rate;   // Vy = Ẏg, m/s
  double load_factor;  // ny
  double pitch_rate;   // ωz1, rad/s
  double bank = 0.0;   // γ, rad
};

class LongitudinalAutopilot {
 public:
  // elevator_trim δB0 and load_factor_ref (ny of the trim, ≈ 1) are where the loops start from.
  LongitudinalAutopilot(const AutopilotDesign& design, double elevator_trim, double load_factor_ref, double frame,
                        LongitudinalLimits limits = {});

  // The elevator δB for step k; advances the integral to k + 1. Exactly one of height / climb_rate commands.
  double elevator(const LongitudinalMeasurement& m, std::optional<double> height_command,
                  std::optional<double> climb_rate_command = std::nullopt, double climb_rate_command_rate = 0.0);
  // A bumpless hand-over: the ny integral shifted so that the last step's elevator `given` would have been `flown`.
  void align_elevator(double given, double flown);

 private:
  AutopilotDesign d_;
  double elevator_trim_, ny_ref_, frame_;
  LongitudinalLimits limits_;
  double integral_ = 0.0;         // of the ny error
  double height_integral_ = 0.0;  // of the height error, m·s
  std::optional<double> captured_height_;  // the command the height integral runs for
};

}  // namespace landsim::control
