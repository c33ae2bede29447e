#pragma once
// docs/specification.md §6, §7, [R] Fig. 1, 3: the roll channel flying the aircraft. A bank command is shaped by a
// reference that respects the roll-rate and roll-acceleration limits of docs/specification.md §7 (|ωx| ≤ 6°/s, |ω̇x| ≤
// 3°/s²), the roll rate the aircraft's aileron can hold (kReferenceRollRateShare) and the bank limit;
// the static loop (2), (10) tracks it "in the large"; near the target — when Δγ = γ − γзад reaches the switching
// value of [R] (31) — the integral loop (14), (26) takes over, its integrator preset so that the aileron does not
// jump (bumpless transfer); a new command leaves it, its output fading over T_ωx. Discrete time at the frame rate.
#include "landsim/control/roll_design.hpp"
#include "landsim/core/units.hpp"

namespace landsim::control {

// The share of the aircraft's full-aileron roll rate k_ωx δmax that the bank reference may ask for (issue 17; at flaps
// 30 and 140 kt the 747's is 5.0°/s, below docs/specification.md §7's 6°/s: docs/autopilot-design.md, "The roll-in at
// landing flaps").
inline constexpr double kReferenceRollRateShare = 1.0;

struct RollLimits {
  double max_bank = 30.0 * units::kDeg;          // rad (F(H) of docs/specification.md §7 is applied by the caller)
  double max_roll_rate = 6.0 * units::kDeg;      // rad/s
  double max_roll_acceleration = 3.0 * units::kDeg;  // rad/s²
  double aileron_authority = 0.35;                         // rad, ± about the trim
};

class RollChannel {
 public:
  RollChannel(const RollRatePlant& plant, double aileron_trim, double frame, RollLimits limits = {},
              double xi_hat = 0.86);

  // The aileron δэ for step k from the bank command, the bank γ and the roll rate ωx; advances to k + 1.
  double aileron(double bank_command, double bank, double roll_rate);

  bool integral_engaged() const { return integral_on_; }
  double reference() const { return ref_; }

 private:
  RollRatePlant plant_;
  StaticRollGains s_;
  IntegralRollGains i_;
  double trim_, frame_, xi_hat_;
  RollLimits limits_;
  double ref_ = 0.0, ref_rate_ = 0.0;  // the shaped bank reference and its rate
  bool started_ = false, integral_on_ = false;
  double integral_ = 0.0, last_command_ = 0.0;
  double left_integral_ = 0.0;  // the integral loop's output when a new command left it, fading over T_ωx
};

}  // namespace landsim::control
