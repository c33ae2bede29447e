#pragma once
// docs/specification.md §6, [R]: the analytic design of the fast roll channel around the aircraft's roll-rate dynamics
// ωx / δэл = k_ωx / (T_ωx p + 1) ([R] (1), (3)).
#include "landsim/stability/transfer_function.hpp"

namespace landsim::control {

struct RollRatePlant {
  double k_wx;  // 1/s per rad of aileron, [R] (3) k_ωx = M̄x^δэл / M̄x^ωx
  double t_wx;  // s, T_ωx = 1 / M̄x^ωx
};

// [R] (2): δэл = kΔγ (γзад − γ) − kγ̇ γ̇.
struct StaticRollGains {
  double k_dgamma;
  double k_gammadot;
};
// [R] (10): the fastest aperiodic loop (13), ξж = 1, Tж = T_ωx: kΔγ = 1/(k_ωx T_ωx), kγ̇ = 1/k_ωx.
StaticRollGains static_roll_gains(const RollRatePlant& p);
// [R] (3): γ / γзад of the static loop; with (10) it is 1 / (T_ωx p + 1)² ([R] (11)).
stability::TransferFunction static_roll_loop(const RollRatePlant& p, const StaticRollGains& g);

// The integral loop ([R] Fig. 3) adds k_i ∫Δγ and the compensating roll feedback kγ, keeping (10).
struct IntegralRollGains {
  double k_i;
  double k_gamma;
};
// [R] (21), (22) (the sign of (20) and the symbol kγ̇ for kγ in (16), (20), (21) are misprints, see
// docs/autopilot-design.md): k_i = 2(1 − ξ̂)/(k_ωx T_ωx²), kγ = 4ξ̂(1 − ξ̂)/(k_ωx T_ωx); ξ̂ = 0.86 gives (26).
IntegralRollGains integral_roll_gains(const RollRatePlant& p, double xi_hat = 0.86);
// [R] (14): γ / γзад of the integral loop.
stability::TransferFunction integral_roll_loop(const RollRatePlant& p, const StaticRollGains& s,
                                               const IntegralRollGains& g);

// [R] (33): the autopilot's servo 1/(T_рм² p² + 2ξ_рм T_рм p + 1) and the booster 1/(T_сп p + 1). [R] gives no
// values; ours are in docs/autopilot-design.md.
struct RollActuators {
  double t_servo = 0.05, xi_servo = 0.7, t_booster = 0.1;  // s, —, s
};
// [R] (34): the integral loop with the actuators (a2 = 1 + kγ̇ k_ωx and b1 = kΔγ k_ωx: the printed kγ in both
// is a misprint, by the structure of [R] Fig. 6).
stability::TransferFunction integral_roll_loop(const RollRatePlant& p, const StaticRollGains& s,
                                               const IntegralRollGains& g, const RollActuators& a);
// [R] (35), (36): the kγ that makes (34)'s denominator divisible by its numerator for a chosen k_i.
double compensating_roll_gain(const RollRatePlant& p, const StaticRollGains& s, double k_i, const RollActuators& a);

// [R] (29)–(31): the switch to the integral loop when Δγ = γ − γзад reaches −T_ωx ωx / (2ξ̂ − 1)
// (= −1.39 T ωx at ξ̂ = 0.86), so that the free motion after the switch is nearly the aperiodic (30).
double switch_bank_error(const RollRatePlant& p, double roll_rate, double xi_hat = 0.86);
// [R] (28) with (31) and Δγ0 = 1: the free motion after the switch, Γ0(p) = T (T p + 1) / (T² p² + 2ξ̂ T p + 1);
// its impulse response is g(t) of [R] (32).
stability::TransferFunction switch_free_motion(const RollRatePlant& p, double xi_hat = 0.86);

}  // namespace landsim::control
