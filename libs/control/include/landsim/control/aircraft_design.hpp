#pragma once
// docs/specification.md §5, §6: the loops of [L] and [R] designed for our aircraft. The free aircraft's
// normal-load-factor and roll-rate dynamics are identified from the plant's own linearization at a trim (short-period
// and roll-subsidence approximations), then every gain follows analytically, and each closed loop is judged by the
// stability toolkit.
#include <string>
#include <vector>

#include "landsim/airframe/jacobian.hpp"
#include "landsim/control/longitudinal_design.hpp"
#include "landsim/control/roll_design.hpp"

namespace landsim::control {

// ny / δ = k_ny / (T² p² + 2ξ T p + 1) and ωz / δ = k_ωz (T_ωz p + 1) / (same), δ the nose-up elevator (−δB),
// from the short-period block (Vy1, ωz1) of the linearization; ny = (V̇y1 + V ωz1)/g. The numerator's lift zeros
// of ny are left out, as [L] (1) does.
struct NyDynamics {
  double k_ny;  // 1/rad
  double t;     // s
  double xi;
  double k_wz;  // 1/s per rad
  double t_wz;  // s
};
NyDynamics ny_dynamics(const airframe::Linearization& lin, const State& trim_state);
// ωx / δэ = k_ωx / (T_ωx p + 1) from the roll-rate row of the lateral block.
RollRatePlant roll_rate_dynamics(const airframe::Linearization& lin);

struct DesignedLoop {
  std::string name;
  stability::TransferFunction closed_loop;
  bool hurwitz;
  std::vector<double> margins;  // μk of [H] (5.2)
  double overshoot;             // of the unit-step response, fraction
  double settling_time;         // s, 2 %
};

struct AutopilotDesign {
  NyDynamics aircraft;
  double pitch_damper = 0;  // μωz of [L] (23), rad of elevator per rad/s (0 when ξ ≥ ξd already)
  NyDynamics damped;        // the aircraft with the damper, [L] (22)
  NyGains ny_gains;         // k̄Δny, k̄и of (52) on the damped aircraft
  double k_delta_ny = 0, k_integral_ny = 0;  // the regulator's own gains, rad per unit ny (and per unit ny·s)
  double xi_opt = 0;        // [L] Table 1 / (61)
  double k_vy = 0, k_h = 0; // [L] (63), (65)
  // Issue 17: Vy_cmd += k_HI ∫(H_cmd − H) dt near the commanded height (LongitudinalLimits::height_integral_band), so
  // that a load-factor reference error (a ny sensor bias, a wrong trim) leaves no height offset; its time constant
  // k_H/k_HI is four settling times of the H loop (64), (65) — the loop "H (64), (65) with the integral" judges it.
  double k_h_integral = 0;
  RollRatePlant roll;
  StaticRollGains roll_static;
  IntegralRollGains roll_integral;
  std::vector<DesignedLoop> loops;  // ny (5), Vy (62), H (64), static roll (3), integral roll (14)
};

// xi_d: the damping the pitch damper gives the ny dynamics before the PI regulator is designed (Table 1's range).
AutopilotDesign design_autopilot(const airframe::Linearization& lin, const State& trim_state, double xi_d = 1.0);

}  // namespace landsim::control
