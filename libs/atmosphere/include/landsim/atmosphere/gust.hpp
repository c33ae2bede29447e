#pragma once
// Discrete 1 − cos gust (MIL-F-8785C §3.7.5, docs/specification.md §2), frozen in space: a gust front at distance
// `start` along the horizontal direction `axis` (runway axes), rising over `length` (d_m) to `amplitude` (v_m) and,
// when `hold` is false, falling back to zero over the next `length` (the full 1 − cos pulse).
#include <Eigen/Core>
#include <cmath>

namespace landsim::atmosphere {

struct Gust {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, horizontal
  double start = 0.0;                               // m along axis
  double length = 30.0;                             // d_m, m
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();  // v_m, runway axes, m/s
  bool hold = false;

  Eigen::Vector3d at(const Eigen::Vector3d& position) const {
    const double x = axis.dot(position) - start;
    if (x <= 0.0) return Eigen::Vector3d::Zero();
    if (hold && x >= length) return amplitude;
    if (!hold && x >= 2.0 * length) return Eigen::Vector3d::Zero();
    return amplitude * (0.5 * (1.0 - std::cos(M_PI * x / length)));
  }
};

}  // namespace landsim::atmosphere
