#pragma once
// The 12-state vector and 4-control vector of docs/specification.md §1 ([A] §2), in the seed's order and axes (GOST
// 20058): body x1 forward, y1 up, z1 to the right wing; earth Xg along the runway, Yg up, Zg to the right.
#include <Eigen/Core>
#include <array>
#include <string_view>

namespace landsim {

enum StateIndex : int {
  kVx = 0,  // Vx1, m/s: ground velocity in body axes
  kVy,      // Vy1
  kVz,      // Vz1
  kWx,      // ωx1, rad/s: body rates
  kWy,      // ωy1
  kWz,      // ωz1
  kPsi,     // ψ yaw, rad (positive nose left, GOST)
  kTheta,   // ϑ pitch, rad
  kGamma,   // γ roll, rad (positive right wing down)
  kXg,      // Xg, m: along the runway
  kYg,      // Yg, m: height
  kZg,      // Zg, m: right of the centreline
  kStateSize
};

enum ControlIndex : int {
  kThrottle = 0,  // δT, 0…1
  kElevator,      // δB, rad, positive trailing edge down (nose-down moment)
  kRudder,        // δH, rad, positive trailing edge left (nose-left... see docs/conventions.md)
  kAileron,       // δэ, rad, positive gives a positive rolling moment mx (right wing down)
  kControlSize
};

// States and controls together: the independent variables of the Jacobians.
inline constexpr int kInputSize = static_cast<int>(kStateSize) + static_cast<int>(kControlSize);

template <class T>
using StateVector = Eigen::Matrix<T, kStateSize, 1>;
template <class T>
using ControlVector = Eigen::Matrix<T, kControlSize, 1>;
using State = StateVector<double>;
using Controls = ControlVector<double>;

inline constexpr std::array<std::string_view, kStateSize> kStateNames{
    "Vx1", "Vy1", "Vz1", "wx1", "wy1", "wz1", "psi", "theta", "gamma", "Xg", "Yg", "Zg"};
inline constexpr std::array<std::string_view, kControlSize> kControlNames{"dT", "dB", "dH", "dA"};

}  // namespace landsim
