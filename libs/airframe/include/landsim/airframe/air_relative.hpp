#pragma once
// Air-relative velocity and angles (docs/specification.md §0, §2): Va = V − Rᵀ·W in body axes, α = −atan(Vya/Vxa), β =
// asin(Vza/Va). Shared by the airframe's right-hand side and by everything that needs air data from a state (autopilot,
// pilot).
#include <cmath>

#include "landsim/core/rotation.hpp"
#include "landsim/core/state.hpp"

namespace landsim::airframe {

template <class T>
struct AirRelative {
  EulerTrig<T> euler;  // of ψ, ϑ, γ
  Matrix3<T> body_to_earth;
  Vector3<T> wind_body;  // the wind in body axes
  Vector3<T> velocity;   // Va, body axes
  T airspeed, alpha_fuselage, beta;
};

template <class T>
AirRelative<T> air_relative(const StateVector<T>& x, const Eigen::Vector3d& wind) {
  using std::asin;
  using std::atan2;
  using std::sqrt;
  AirRelative<T> a;
  a.euler = euler_trig(x[kPsi], x[kTheta], x[kGamma]);
  a.body_to_earth = body_to_earth(a.euler);
  a.wind_body = a.body_to_earth.transpose() * wind.cast<T>();
  a.velocity = Vector3<T>(x[kVx], x[kVy], x[kVz]) - a.wind_body;
  a.airspeed = sqrt(a.velocity.squaredNorm());
  a.alpha_fuselage = -atan2(a.velocity[1], a.velocity[0]);
  a.beta = asin(a.velocity[2] / a.airspeed);
  return a;
}

}  // namespace landsim::airframe
