// Mean wind, shear and 1 − cos gusts (docs/specification.md §2).
#include <gtest/gtest.h>

#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/core/units.hpp"

using namespace landsim::atmosphere;
using landsim::units::kDeg;

TEST(MeanWind, MeteorologicalDirectionIsWhereTheWindComesFrom) {
  // Runway 09 (heading 090°), wind from 090° at 10 m/s: a pure headwind, blowing towards −Xg.
  const Eigen::Vector3d w = wind_in_runway_axes(10.0, 90 * kDeg, WindConvention::kMeteorological, 90 * kDeg);
  EXPECT_NEAR(w.x(), -10.0, 1e-12);
  EXPECT_NEAR(w.z(), 0.0, 1e-12);
  // From 000° (north) on runway 09: blows south, i.e. to the right of the runway (+Zg).
  const Eigen::Vector3d c = wind_in_runway_axes(10.0, 0.0, WindConvention::kMeteorological, 90 * kDeg);
  EXPECT_NEAR(c.z(), 10.0, 1e-12);
  // Navigational: the direction it blows to.
  const Eigen::Vector3d n = wind_in_runway_axes(10.0, 90 * kDeg, WindConvention::kNavigational, 90 * kDeg);
  EXPECT_NEAR(n.x(), 10.0, 1e-12);
}

TEST(MeanWind, LogarithmicShearEqualsTheReferenceAtTwentyFeet) {
  MeanWind m;
  m.at_reference = {-10, 0, 0};
  m.shear = true;
  EXPECT_NEAR(m.at(m.reference_height).x(), -10.0, 1e-12);
  EXPECT_LT(std::abs(m.at(2.0).x()), 10.0);   // weaker near the ground
  EXPECT_GT(std::abs(m.at(100.0).x()), 10.0);  // stronger aloft
  EXPECT_NEAR(m.at(100.0).x(), -10.0 * std::log(100.0 / m.roughness) / std::log(6.096 / m.roughness), 1e-12);
}

TEST(Gust, OneMinusCosineShape) {
  Gust g;
  g.start = 100;
  g.length = 50;
  g.amplitude = {0, -4, 0};
  EXPECT_EQ(g.at({99, 0, 0}).y(), 0.0);
  EXPECT_NEAR(g.at({125, 0, 0}).y(), -2.0, 1e-12);  // half-way up
  EXPECT_NEAR(g.at({150, 0, 0}).y(), -4.0, 1e-12);  // peak at d_m
  EXPECT_NEAR(g.at({200, 0, 0}).y(), 0.0, 1e-12);   // back to zero at 2·d_m
  g.hold = true;
  EXPECT_NEAR(g.at({400, 0, 0}).y(), -4.0, 1e-12);
}
