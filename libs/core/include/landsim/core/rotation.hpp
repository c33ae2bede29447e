#pragma once
// Body → earth (landing axes) rotation, read off the kinematic equations for Ẋg, Ẏg, Żg of [A] §2
// (docs/specification.md §1): [Ẋg Ẏg Żg]ᵀ = R(ψ, ϑ, γ)·[Vx1 Vy1 Vz1]ᵀ.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace landsim {

template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

// The sines and cosines of the Euler angles ψ, ϑ, γ: taken once for the rotation and the kinematics (issue 14).
template <class T>
struct EulerTrig {
  T cp, sp, ct, st, cg, sg;
};

template <class T>
EulerTrig<T> euler_trig(const T& psi, const T& theta, const T& gamma) {
  using std::cos;
  using std::sin;
  return {cos(psi), sin(psi), cos(theta), sin(theta), cos(gamma), sin(gamma)};
}

template <class T>
Matrix3<T> body_to_earth(const EulerTrig<T>& a) {
  const T &cp = a.cp, &sp = a.sp, &ct = a.ct, &st = a.st, &cg = a.cg, &sg = a.sg;
  Matrix3<T> r;
  r << cp * ct, -cp * st * cg + sp * sg, sp * cg + cp * st * sg,  //
      st, ct * cg, -ct * sg,                                      //
      -sp * ct, cp * sg + sp * st * cg, cp * cg - sp * st * sg;
  return r;
}

template <class T>
Matrix3<T> body_to_earth(const T& psi, const T& theta, const T& gamma) {
  return body_to_earth(euler_trig(psi, theta, gamma));
}

}  // namespace landsim
