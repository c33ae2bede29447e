// Body → earth rotation read off [A] §2's kinematic equations (docs/specification.md §1).
#include <gtest/gtest.h>

#include "landsim/core/rotation.hpp"

using landsim::body_to_earth;

TEST(Rotation, IsOrthonormal) {
  const Eigen::Matrix3d r = body_to_earth(0.3, -0.2, 0.5);
  EXPECT_TRUE((r * r.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
}

TEST(Rotation, FollowsTheSeedsSignConventions) {
  // Positive pitch raises the nose: body x has an upward earth component.
  EXPECT_GT(body_to_earth(0.0, 0.1, 0.0)(1, 0), 0.0);
  // Positive yaw turns the nose left, towards −Zg.
  EXPECT_LT(body_to_earth(0.1, 0.0, 0.0)(2, 0), 0.0);
  // Positive roll lowers the right wing: body z (right wing) gets a downward component.
  EXPECT_LT(body_to_earth(0.0, 0.0, 0.1)(1, 2), 0.0);
}
