// Density laws (docs/specification.md §1, §2).
#include <gtest/gtest.h>

#include "landsim/atmosphere/density.hpp"

using namespace landsim::atmosphere;

TEST(Density, SeedLawAsPrinted) {
  EXPECT_DOUBLE_EQ(density(DensityModel::kSeedLaw, 0.0), 1.225);
  EXPECT_DOUBLE_EQ(density(DensityModel::kSeedLaw, 1000.0), 1.225 * std::pow(1 - 2.29e-2, 4.255));
}

TEST(Density, IsaTroposphereMatchesTheStandardTable) {
  // ICAO standard atmosphere: 1.1117 kg/m³ at 1000 m, 0.7364 kg/m³ at 5000 m.
  EXPECT_NEAR(density(DensityModel::kIsa, 1000.0), 1.1117, 5e-4);
  EXPECT_NEAR(density(DensityModel::kIsa, 5000.0), 0.7364, 5e-4);
  // The seed's law is within 1 % of ISA below 1 km, the height range of an approach.
  EXPECT_NEAR(density(DensityModel::kSeedLaw, 1000.0) / density(DensityModel::kIsa, 1000.0), 1.0, 0.01);
}
