#include "landsim/control/roll_channel.hpp"

#include <algorithm>
#include <cmath>

namespace landsim::control {

RollChannel::RollChannel(const RollRatePlant& plant, double aileron_trim, double frame, RollLimits limits,
                         double xi_hat)
    : plant_(plant),
      s_(static_roll_gains(plant)),
      i_(integral_roll_gains(plant, xi_hat)),
      trim_(aileron_trim),
      frame_(frame),
      xi_hat_(xi_hat),
      limits_(limits) {
  // Issue 17: a reference the aircraft can follow — at most a share of the steady roll rate that full aileron holds
  // against the roll damping, k_ωx δmax ([R] (3) in steady state), the rest left to the loop.
  limits_.max_roll_rate =
      std::min(limits_.max_roll_rate, kReferenceRollRateShare * plant.k_wx * limits_.aileron_authority);
}

double RollChannel::aileron(double bank_command, double bank, double roll_rate) {
  const double target = std::clamp(bank_command, -limits_.max_bank, limits_.max_bank);
  if (!started_ || std::abs(target - last_command_) > 1e-9) {
    if (!started_) ref_ = bank, ref_rate_ = roll_rate;
    started_ = true;
    if (integral_on_ && std::abs(target - last_command_) > 1e-9) {  // a new command: "in the large"
      integral_on_ = false;
      left_integral_ = integral_ - i_.k_gamma * bank;  // its output, faded out below: leaving it is bumpless too
    }
    last_command_ = target;
  }
  // The reference: the fastest approach to the target within the rate and acceleration limits (bang-bang in
  // acceleration, braking when the remaining angle equals the stopping distance).
  const double a = limits_.max_roll_acceleration, w = limits_.max_roll_rate;
  const double remaining = target - ref_;
  const double braking = ref_rate_ * std::abs(ref_rate_) / (2.0 * a);
  const double wanted = std::abs(remaining - braking) < 1e-12 ? 0.0 : std::copysign(1.0, remaining - braking);
  ref_rate_ = std::clamp(ref_rate_ + wanted * a * frame_, -w, w);
  if (std::abs(remaining) < std::abs(ref_rate_) * frame_ || (remaining * ref_rate_ < 0 && std::abs(remaining) < 1e-4)) {
    ref_ = target, ref_rate_ = 0.0;
  } else {
    ref_ += ref_rate_ * frame_;
  }
  // [R] (31): switch to the integral loop once the reference has arrived and Δγ reaches −T ωx / (2ξ̂ − 1).
  const double dgamma = bank - target;
  if (!integral_on_ && ref_ == target) {
    const double switch_at = switch_bank_error(plant_, roll_rate, xi_hat_);
    const bool approaching = dgamma * roll_rate < 0.0;
    if (!approaching || std::abs(dgamma) <= std::abs(switch_at)) {
      integral_on_ = true;
      integral_ = i_.k_gamma * bank;  // bumpless: k_i ∫ − kγ γ = 0 at the switch
    }
  }
  double u = s_.k_dgamma * (ref_ - bank) - s_.k_gammadot * roll_rate;
  if (integral_on_) {
    u += integral_ - i_.k_gamma * bank;
  } else {
    u += left_integral_;
    left_integral_ *= std::exp(-frame_ / plant_.t_wx);
  }
  const double limited = std::clamp(u, -limits_.aileron_authority, limits_.aileron_authority);
  if (integral_on_ && limited == u) integral_ += i_.k_i * (ref_ - bank) * frame_;  // anti-windup
  return trim_ + limited;
}

}  // namespace landsim::control
