// Dryden turbulence as a shared frozen field (docs/specification.md §2; MIL-F-8785C).
#include <gtest/gtest.h>

#include <cmath>

#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/core/units.hpp"

using namespace landsim::atmosphere;
using landsim::units::kFoot;
using landsim::units::kKnot;

TEST(DrydenScales, LowAltitudeFormulas) {
  const double w20 = 30 * kKnot;  // moderate
  const DrydenScales s = dryden_scales(500 * kFoot, w20);
  EXPECT_NEAR(s.length_w, 500 * kFoot, 1e-9);
  EXPECT_NEAR(s.length_u, 500 / std::pow(0.177 + 0.000823 * 500, 1.2) * kFoot, 1e-9);
  EXPECT_NEAR(s.sigma_w, 0.1 * w20, 1e-12);
  EXPECT_NEAR(s.sigma_u, 0.1 * w20 / std::pow(0.177 + 0.000823 * 500, 0.4), 1e-12);
  // At 1000 ft the components are equal, as MIL-F-8785C intends.
  const DrydenScales t = dryden_scales(1000 * kFoot, w20);
  EXPECT_NEAR(t.sigma_u, t.sigma_w, 0.01 * t.sigma_w);
}

TEST(DrydenField, SameSeedSameFieldEverywhere) {
  const DrydenField a(42, 15 * kKnot), b(42, 15 * kKnot), c(43, 15 * kKnot);
  const Eigen::Vector3d p(-3000, 150, 20);
  EXPECT_EQ(a.at(p, 150), b.at(p, 150));
  EXPECT_NE(a.at(p, 150), c.at(p, 150));
}

TEST(DrydenField, TheAvx2SumGivesTheBaselineBitsAndAtTakesTheSameComponents) {
  // The mode sum is built for two instruction sets and the CPU's is chosen at run time (issue 14): a host with AVX2
  // and one without must fly the same turbulence, to the bit, for runs spread over hosts to agree.
  if (!DrydenField::runs_on(DrydenField::VectorIsa::kAvx2)) GTEST_SKIP() << "this CPU or build has no AVX2";
  const DrydenField d(2026, 30 * kKnot);
  for (int i = 0; i < 2000; ++i) {
    // Points over a landing's whole span, normalized positions up to tens of scale lengths.
    const Eigen::Vector3d p(-40.0 + 0.0371 * i, 0.6 + 0.00113 * i, std::sin(0.37 * i) * 3.0);
    const Eigen::Vector3d baseline = d.unit_on(DrydenField::VectorIsa::kBaseline, p);
    const Eigen::Vector3d avx2 = d.unit_on(DrydenField::VectorIsa::kAvx2, p);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(baseline[c], avx2[c]) << "point " << i << ", component " << c;
  }
  // at() sums only the components it takes (horizontal at p/L_u, vertical at p/L_w): the same as unit()'s.
  const Eigen::Vector3d p(-3000, 150, 20);
  const DrydenScales s = dryden_scales(150, 30 * kKnot);
  const Eigen::Vector3d gust = d.at(p, 150), h = d.unit(p / s.length_u), v = d.unit(p / s.length_w);
  EXPECT_EQ(gust, Eigen::Vector3d(s.sigma_u * h[0], s.sigma_w * v[1], s.sigma_u * h[2]));
}

TEST(DrydenField, UnitFieldHasUnitVarianceAndDrydenCorrelation) {
  // Along a line, the longitudinal correlation of the Dryden field is exp(−r/L) and the transverse one
  // (1 − r/(2L))·exp(−r/L) (L = 1 for the unit field). Averaged over many independent fields.
  const int fields = 40, points = 400;
  double var_u = 0, var_v = 0, r1_u = 0, r1_v = 0;
  const double lag = 1.0, spacing = 7.3;
  for (int f = 0; f < fields; ++f) {
    const DrydenField d(1000 + f, 1.0);
    for (int i = 0; i < points; ++i) {
      const Eigen::Vector3d p(i * spacing, 0.3 * i, -0.7 * i);
      const Eigen::Vector3d u0 = d.unit(p), u1 = d.unit(p + Eigen::Vector3d(lag, 0, 0));
      var_u += u0.x() * u0.x();
      var_v += u0.y() * u0.y();
      r1_u += u0.x() * u1.x();
      r1_v += u0.y() * u1.y();
    }
  }
  const double n = fields * points;
  EXPECT_NEAR(var_u / n, 1.0, 0.08);
  EXPECT_NEAR(var_v / n, 1.0, 0.08);
  EXPECT_NEAR(r1_u / var_u, std::exp(-lag), 0.05);
  EXPECT_NEAR(r1_v / var_v, (1 - lag / 2) * std::exp(-lag), 0.05);
}

TEST(WindField, TurbulenceIsFrozenAndCarriedByTheMeanWind) {
  MeanWind mean;
  mean.at_reference = {-8, 0, 3};
  const WindField w(mean, DrydenField(7, 15 * kKnot), {});
  const Eigen::Vector3d p(-2000, 200, 0);
  // What is at p at t = 0 is at p + W·t at t.
  const Eigen::Vector3d moved = p + mean.at_reference * 5.0;
  EXPECT_TRUE(w.at(p, 0.0).isApprox(w.at(moved, 5.0), 1e-12));
}
