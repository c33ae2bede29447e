#pragma once
// Touchdown (docs/specification.md §1): the lower main-gear contact point reaches the ground. The gear point (body
// axes) is mirrored about the plane of symmetry; its height is Yg + the earth-vertical component of R·r_gear.
#include <algorithm>

#include "landsim/airframe/aircraft.hpp"
#include "landsim/core/rotation.hpp"
#include "landsim/core/state.hpp"

namespace landsim::airframe {

inline double main_gear_height(const State& x, const Aircraft& ac) {
  const Eigen::RowVector3d up = body_to_earth(x[kPsi], x[kTheta], x[kGamma]).row(1);
  const Eigen::Vector3d left(ac.main_gear.x(), ac.main_gear.y(), -ac.main_gear.z());
  return x[kYg] + std::min(up.dot(ac.main_gear), up.dot(left));
}

}  // namespace landsim::airframe
