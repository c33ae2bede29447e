#include "landsim/control/aircraft_design.hpp"

#include <cmath>
#include <stdexcept>

#include "landsim/stability/hurwitz.hpp"
#include "landsim/stability/step_response.hpp"

namespace landsim::control {

NyDynamics ny_dynamics(const airframe::Linearization& lin, const State& x) {
  const double a11 = lin.a(kVy, kVy), a12 = lin.a(kVy, kWz), a21 = lin.a(kWz, kVy), a22 = lin.a(kWz, kWz);
  const double b1 = -lin.b(kVy, kElevator), b2 = -lin.b(kWz, kElevator);  // nose-up elevator
  const double d0 = a11 * a22 - a12 * a21, d1 = -(a11 + a22);
  if (!(d0 > 0 && d1 > 0)) throw std::runtime_error("the short-period approximation is not stable at this trim");
  const double v = x[kVx];
  const double c0 = a21 * b1 - a11 * b2;  // ωz numerator: b2 p + c0
  NyDynamics d;
  d.t = 1.0 / std::sqrt(d0);
  d.xi = d1 * d.t / 2.0;
  d.k_ny = v * c0 / (kGravity * d0);
  d.k_wz = c0 / d0;
  d.t_wz = b2 / c0;
  return d;
}

RollRatePlant roll_rate_dynamics(const airframe::Linearization& lin) {
  const double lp = lin.a(kWx, kWx), ld = lin.b(kWx, kAileron);
  if (!(lp < 0)) throw std::runtime_error("no roll damping at this trim");
  return {-ld / lp, -1.0 / lp};
}

namespace {
DesignedLoop judge(const std::string& name, const stability::TransferFunction& w, double duration) {
  DesignedLoop l{name, w, stability::is_hurwitz(w.den), stability::stability_margins(w.den), 0, 0};
  if (l.hurwitz) {
    const stability::StepMetrics m = stability::step_metrics(w, duration);
    l.overshoot = m.overshoot;
    l.settling_time = m.settling_time;
  }
  return l;
}
}  // namespace

AutopilotDesign design_autopilot(const airframe::Linearization& lin, const State& trim_state, double xi_d) {
  AutopilotDesign d;
  d.aircraft = ny_dynamics(lin, trim_state);
  d.damped = d.aircraft;
  if (d.aircraft.xi < xi_d) {  // [L] (22), (23)
    const NyDynamics& a = d.aircraft;
    d.pitch_damper = pitch_damper_gain(a.xi, a.t, a.k_wz, a.t_wz, xi_d);
    const double s = 1.0 + a.k_wz * d.pitch_damper;
    d.damped = {a.k_ny / s, a.t / std::sqrt(s), (2 * a.xi * a.t + a.k_wz * a.t_wz * d.pitch_damper) / (2 * a.t * std::sqrt(s)),
                a.k_wz / s, a.t_wz};
  }
  const NyDynamics& p = d.damped;
  d.ny_gains = astatic_ny_gains(p.xi, p.t);
  d.k_delta_ny = d.ny_gains.k_delta / p.k_ny;
  d.k_integral_ny = d.ny_gains.k_integral / p.k_ny;
  d.xi_opt = optimal_damping(p.xi);
  d.k_vy = astatic_vy_gain(d.xi_opt, p.t);
  d.k_h = astatic_height_gain(d.xi_opt, p.t);
  d.roll = roll_rate_dynamics(lin);
  d.roll_static = static_roll_gains(d.roll);
  d.roll_integral = integral_roll_gains(d.roll);
  const double horizon = 40.0 * std::max(p.t, d.roll.t_wx);
  d.loops.push_back(judge("ny, astatic PI (5), (52)", ny_loop(p.xi, p.t, d.ny_gains), horizon));
  d.loops.push_back(judge("Vy (62), (63)", vy_loop_astatic(p.xi, p.t, d.ny_gains, d.k_vy), 2 * horizon));
  d.loops.push_back(judge("H (64), (65)", height_loop_astatic(p.xi, p.t, d.ny_gains, d.k_vy, d.k_h), 4 * horizon));
  d.k_h_integral = d.k_h / (4.0 * d.loops.back().settling_time);
  d.loops.push_back(judge("H (64), (65) with the integral",
                          height_loop_with_integral(p.xi, p.t, d.ny_gains, d.k_vy, d.k_h, d.k_h_integral), 40 * horizon));
  d.loops.push_back(judge("roll, static (3), (10)", static_roll_loop(d.roll, d.roll_static), horizon));
  d.loops.push_back(
      judge("roll, integral (14), (26)", integral_roll_loop(d.roll, d.roll_static, d.roll_integral), horizon));
  return d;
}

}  // namespace landsim::control
