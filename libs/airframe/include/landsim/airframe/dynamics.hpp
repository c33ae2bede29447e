#pragma once
// The 12-state nonlinear airframe of [A] §2 (docs/specification.md §1) as a pure function ẋ = f(x, u, environment).
// Templated on the scalar so Eigen's AutoDiff gives the exact Jacobians ∂f/∂x, ∂f/∂u (jacobian.hpp).
// Corrections of the printed equations (docs/specification.md §1): thrust P·sin φp in V̇y1; V̇z1 = Z1/m − ωx1·Vy1 +
// ωy1·Vx1 + g·cosϑ·sinγ; full Euler moment equations I·ω̇ + ω×(I·ω) = M, with a switch that drops ω×(I·ω) (the printed
// form).
#include <cmath>
#include <optional>

#include "landsim/airframe/aircraft.hpp"
#include "landsim/airframe/air_relative.hpp"
#include "landsim/atmosphere/density.hpp"
#include "landsim/core/constants.hpp"
#include "landsim/core/rotation.hpp"
#include "landsim/core/state.hpp"

namespace landsim::airframe {

// What the plant receives per step besides its state and controls (docs/specification.md §2): the wind at the aircraft
// (runway axes) and its rate along the path (used for α̇, β̇), and the density: the law of the height, or the
// atmosphere's figure at the vehicle held over the frame as its wind is (the plant flies AirData(i, k):
// docs/topic-contract.md).
struct Environment {
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();
  Eigen::Vector3d wind_rate = Eigen::Vector3d::Zero();
  atmosphere::DensityModel density = atmosphere::DensityModel::kSeedLaw;
  std::optional<double> held_density;  // kg/m³: replaces the law when set
};

struct ModelOptions {
  bool gyroscopic = true;  // false: ω̇ = I⁻¹·M exactly as printed in [A]
};

// Everything the right-hand side computes, for outputs and tests.
template <class T>
struct Evaluation {
  StateVector<T> xdot;
  T alpha_fuselage, alpha, beta, airspeed, alpha_dot, beta_dot;
  T density, dynamic_pressure, thrust;
  T lift_coefficient, drag_coefficient;  // Cy (with rate terms), Cx: semi-body axes
  Vector3<T> force_body;   // aerodynamic + thrust, N (gravity excluded)
  Vector3<T> moment_body;  // N·m
  T normal_load_factor;    // ny = (Y1 + P·sin φp)/(m·g)
};

template <class T>
Evaluation<T> evaluate(const StateVector<T>& x, const ControlVector<T>& u, const Environment& env,
                       const Aircraft& ac, const Configuration& cfg, const ModelOptions& opt = {}) {
  using std::sqrt;
  const Coefficients& c = cfg.coefficients;
  Evaluation<T> e;

  const Vector3<T> v(x[kVx], x[kVy], x[kVz]);
  const Vector3<T> w(x[kWx], x[kWy], x[kWz]);

  // Air-relative velocity in body axes (docs/specification.md §2): ground velocity − wind rotated into body axes.
  const AirRelative<T> air = air_relative(x, env.wind);
  const Matrix3<T>& r = air.body_to_earth;
  const Vector3<T>& wind_body = air.wind_body;
  const Vector3<T>& va = air.velocity;
  const T vxy2 = va[0] * va[0] + va[1] * va[1];
  const T vxy = sqrt(vxy2);
  e.airspeed = air.airspeed;
  const T& V = e.airspeed;
  e.alpha_fuselage = air.alpha_fuselage;  // docs/specification.md §0: α = −atan(Vya/Vxa)
  e.alpha = e.alpha_fuselage + ac.wing_setting;
  e.beta = air.beta;
  // cos αф, sin αф of αф = −atan2(Vya, Vxa), as the components over their norm: no trigonometry (issue 14).
  const T ca = va[0] / vxy, sa = -va[1] / vxy;

  e.density = env.held_density ? T(*env.held_density) : atmosphere::density(env.density, x[kYg]);
  e.dynamic_pressure = 0.5 * e.density * V * V;
  const T qs = e.dynamic_pressure * ac.wing_area;
  // [A] §2: P = δT·Pmax·(ρ/ρ0)^0.75, the power as √(r·√r): two instructions instead of pow (issue 14).
  const T density_ratio = e.density / kSeaLevelDensity;
  e.thrust = u[kThrottle] * ac.thrust_max * sqrt(density_ratio * sqrt(density_ratio));
  const T thrust_x = e.thrust * std::cos(ac.thrust_angle), thrust_y = e.thrust * std::sin(ac.thrust_angle);

  // Rates in the semi-body axes, where the moment coefficients are defined ([A]: M_x1 = M_x·cos αφ + M_y·sin αφ …).
  const T wx_s = w[0] * ca - w[1] * sa;
  const T wy_s = w[0] * sa + w[1] * ca;
  const T lat_rate = ac.span / (2.0 * V);  // ω̄x, ω̄y = ω·l/(2V)
  const T lon_rate = ac.chord / V;         // ω̄z, ᾱ = (ω, α̇)·b/V

  // Forces without α̇ ([A] coefficient forms; drag polar on the printed Cy).
  const T cy_static = c.cy0 + c.cy_alpha * e.alpha + c.cy_elevator * u[kElevator] + c.cy_stabilizer * cfg.stabilizer;
  const T cx = c.cx0 + c.cx_a * cy_static + c.cx_b * cy_static * cy_static + c.cx_elevator * u[kElevator] +
               c.cx_stabilizer * cfg.stabilizer;
  const T cz = c.cz_beta * e.beta + c.cz_rudder * u[kRudder];
  const T lift0 = (cy_static + c.cy_pitch_rate * w[2] * lon_rate) * qs;
  const T drag = cx * qs, side = cz * qs;
  auto body_x = [&](const T& lift) { return drag * ca - lift * sa; };  // X1 = X cos αφ − Y sin αφ
  auto body_y = [&](const T& lift) { return drag * sa + lift * ca; };  // Y1 = X sin αφ + Y cos αφ

  const T g = kGravity;
  const T &st = air.euler.st, &ct = air.euler.ct, &sg = air.euler.sg, &cg = air.euler.cg;
  auto accelerations = [&](const T& lift) {
    Vector3<T> a;
    a[0] = (thrust_x - body_x(lift)) / ac.mass + w[2] * v[1] - w[1] * v[2] - g * st;
    a[1] = (thrust_y + body_y(lift)) / ac.mass + w[0] * v[2] - w[2] * v[0] - g * ct * cg;
    a[2] = side / ac.mass - w[0] * v[1] + w[1] * v[0] + g * ct * sg;
    return a;
  };
  // d/dt of the air-relative body velocity: V̇ + ω×(Rᵀw) − Rᵀẇ.
  const Vector3<T> wind_terms = w.cross(wind_body) - r.transpose() * env.wind_rate.cast<T>();
  auto alpha_rate = [&](const Vector3<T>& vdot) {
    const Vector3<T> vadot = vdot + wind_terms;
    return -(va[0] * vadot[1] - va[1] * vadot[0]) / vxy2;
  };
  // α̇ enters the lift through Cy^ᾱ; the lift is linear in α̇, so α̇ = α̇0 / (1 − k) exactly.
  const Vector3<T> a0 = accelerations(lift0);
  const T alpha_dot0 = alpha_rate(a0);
  const T k = -qs * c.cy_alpha_dot * lon_rate / (ac.mass * vxy);
  e.alpha_dot = alpha_dot0 / (1.0 - k);
  const T lift = lift0 + c.cy_alpha_dot * e.alpha_dot * lon_rate * qs;
  const Vector3<T> vdot = accelerations(lift);
  const Vector3<T> vadot = vdot + wind_terms;
  e.beta_dot = (vadot[2] * V * V - va[2] * va.dot(vadot)) / (V * V * vxy);

  e.lift_coefficient = lift / qs;
  e.drag_coefficient = cx;
  e.force_body = Vector3<T>(thrust_x - body_x(lift), thrust_y + body_y(lift), side);
  e.normal_load_factor = e.force_body[1] / (ac.mass * g);

  // Moments ([A] coefficient forms), semi-body → body.
  const T mx = c.mx_aileron * u[kAileron] + c.mx_beta * e.beta + c.mx_rudder * u[kRudder] +
               (c.mx_roll_rate * wx_s + c.mx_yaw_rate * wy_s) * lat_rate;
  const T my = c.my_beta * e.beta + c.my_rudder * u[kRudder] + c.my_aileron * u[kAileron] +
               (c.my_roll_rate * wx_s + c.my_yaw_rate * wy_s + c.my_beta_dot * e.beta_dot) * lat_rate;
  const T mz = c.mz0 + c.mz_alpha * e.alpha + c.mz_elevator * u[kElevator] + c.mz_stabilizer * cfg.stabilizer +
               (c.mz_pitch_rate * w[2] + c.mz_alpha_dot * e.alpha_dot) * lon_rate +
               cy_static * (ac.cg - 25.0) * 0.01;
  const T mx_s = mx * qs * ac.span, my_s = my * qs * ac.span, mz_s = mz * qs * ac.chord;
  e.moment_body = Vector3<T>(mx_s * ca + my_s * sa, -mx_s * sa + my_s * ca, mz_s);

  // Rotational dynamics: I·ω̇ = M − ω×(I·ω), I = [[Ix, −Ixy, 0], [−Ixy, Iy, 0], [0, 0, Iz]].
  Matrix3<T> inertia;
  inertia << T(ac.ix), T(-ac.ixy), T(0), T(-ac.ixy), T(ac.iy), T(0), T(0), T(0), T(ac.iz);
  Vector3<T> rhs = e.moment_body;
  if (opt.gyroscopic) rhs -= w.cross(inertia * w);
  const T det = ac.ix * ac.iy - ac.ixy * ac.ixy;
  Vector3<T> wdot;
  wdot[0] = (ac.iy * rhs[0] + ac.ixy * rhs[1]) / det;  // [A]: (Iy·Mx + Ixy·My)/(Ix·Iy − Ixy²)
  wdot[1] = (ac.ixy * rhs[0] + ac.ix * rhs[1]) / det;  // [A]: (Ixy·Mx + Ix·My)/(Ix·Iy − Ixy²)
  wdot[2] = rhs[2] / ac.iz;

  // Kinematics [A] §2.
  const T yaw_pitch = w[1] * cg - w[2] * sg;
  const Vector3<T> pos_dot = r * v;
  e.xdot << vdot[0], vdot[1], vdot[2], wdot[0], wdot[1], wdot[2],  //
      yaw_pitch / ct,                                               // ψ̇
      w[2] * cg + w[1] * sg,                                        // ϑ̇
      w[0] - yaw_pitch * (st / ct),                                 // γ̇ (tan ϑ)
      pos_dot[0], pos_dot[1], pos_dot[2];
  return e;
}

template <class T>
StateVector<T> derivative(const StateVector<T>& x, const ControlVector<T>& u, const Environment& env,
                          const Aircraft& ac, const Configuration& cfg, const ModelOptions& opt = {}) {
  return evaluate(x, u, env, ac, cfg, opt).xdot;
}

}  // namespace landsim::airframe
