// docs/specification.md §3: ILS deviations, DDM and Z.
#include <gtest/gtest.h>

#include <cmath>

#include "landsim/core/units.hpp"
#include "landsim/nav/ils.hpp"

using landsim::nav::IlsGeometry;
using landsim::nav::ils_deviation;

namespace {
constexpr double kDeg = landsim::units::kDeg;
}

TEST(Ils, OnTheGlideslopeAndCourseEverythingIsZero) {
  const IlsGeometry g;
  const double range = 8000.0;
  const auto d = ils_deviation({-range, range * std::tan(3 * kDeg), 0.0}, g);
  EXPECT_NEAR(d.glideslope, 0.0, 1e-15);
  EXPECT_NEAR(d.localizer, 0.0, 1e-15);
  EXPECT_NEAR(d.glideslope_ddm, 0.0, 1e-15);
  EXPECT_EQ(d.z, 0.0);
}

TEST(Ils, SeedFormulasWithTheAntennasAtTheOrigin) {
  // [A]: εr = arctg(Yg/Xg) − θгл, εk = arctg(Zg/Xg), Xg the range.
  IlsGeometry g;
  g.localizer_x = 0.0;
  const auto d = ils_deviation({-5000.0, 300.0, 120.0}, g);
  EXPECT_NEAR(d.glideslope, std::atan(300.0 / 5000.0) - 3 * kDeg, 1e-15);
  EXPECT_NEAR(d.localizer, std::atan(120.0 / 5000.0), 1e-15);
}

TEST(Ils, LocalizerDdmIsLinearToTwoPointFourDegreesThenSaturates) {
  const IlsGeometry g;
  const double r = 12000.0 + g.localizer_x;  // range from the localizer antenna
  const auto at = [&](double deg) { return ils_deviation({g.localizer_x - r, 600.0, r * std::tan(deg * kDeg)}, g); };
  EXPECT_NEAR(at(1.2).localizer_ddm, 0.1, 1e-12);
  EXPECT_NEAR(at(-2.4).localizer_ddm, -0.2, 1e-12);
  EXPECT_NEAR(at(10.0).localizer_ddm, 0.2, 1e-15);   // saturated, the sign kept
  EXPECT_NEAR(at(-40.0).localizer_ddm, -0.2, 1e-15);
  EXPECT_GT(at(1.2).z, 0.0);  // right of the axis: Z positive, as εk
}

TEST(Ils, GlideslopeDdmSensitivity) {
  const IlsGeometry g;
  const double range = 6000.0;
  const auto above = ils_deviation({-range, range * std::tan((3 + 0.36) * kDeg), 0.0}, g);
  EXPECT_NEAR(above.glideslope, 0.36 * kDeg, 1e-12);
  EXPECT_NEAR(above.glideslope_ddm, 0.0875, 1e-9);
  const auto far_below = ils_deviation({-range, 10.0, 0.0}, g);
  EXPECT_NEAR(far_below.glideslope_ddm, -0.0875, 1e-15);
}

// The beams as received (scenario key `ils:`): a point on the received course and path reads zero deviation, and its
// navigation Z is zero; the true path and axis are where they were (glideslope_height, Zg).
TEST(Ils, MisalignedBeamsAreZeroOnTheReceivedCourseAndPath) {
  IlsGeometry g;
  g.localizer_offset = 0.15 * kDeg;
  g.glideslope_offset = -0.2 * kDeg;
  const double x = -5000.0;
  const double y = landsim::nav::received_glideslope_height(x, g), z = (g.localizer_x - x) * std::tan(g.localizer_offset);
  const auto d = ils_deviation({x, y, z}, g);
  EXPECT_NEAR(d.localizer, 0.0, 1e-15);
  EXPECT_NEAR(d.glideslope, 0.0, 1e-15);
  EXPECT_NEAR(d.z, 0.0, 1e-12);
  EXPECT_GT(z, 20.0);  // 8000 m × tan 0.15° ≈ 21 m right of the runway's axis
  EXPECT_NEAR(y - landsim::nav::glideslope_height(x, g), -5000.0 * (std::tan(3 * kDeg) - std::tan(2.8 * kDeg)), 1e-9);
  // On the received course the navigation Z does not change along it.
  EXPECT_NEAR(landsim::nav::received_z_rate(70.0, -70.0 * std::tan(g.localizer_offset), g), 0.0, 1e-15);
}

TEST(Ils, AnUnbiasedBeamsZIsZgToTheBit) {
  const IlsGeometry g;
  for (double z : {0.0, -0.0, 1e-300, -17.25})
    EXPECT_EQ(std::signbit(ils_deviation({-4000.0, 200.0, z}, g).z), std::signbit(z)) << z;
  EXPECT_EQ(landsim::nav::received_z_rate(70.0, -0.0, g), -0.0);
  EXPECT_TRUE(std::signbit(landsim::nav::received_z_rate(70.0, -0.0, g)));
}
