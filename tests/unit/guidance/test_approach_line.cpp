// docs/specification.md §14, [S] (2), (3), (28), (29): the seed's printed components of the ship and wind on the line.
#include <gtest/gtest.h>

#include "landsim/core/units.hpp"
#include "landsim/guidance/approach_line.hpp"

using namespace landsim;
using namespace landsim::guidance;

TEST(ApproachLine, SeedShipAndWindComponents) {
  const double deg = units::kDeg;
  const auto c = line_conditions(67.5 * deg, 20 * units::kKnot, 32.5 * deg, 10.0, 135 * deg);
  // [S] §3: W_K,X = 8.4, W_K,Z = −5.9, U_X = 3.8, U_Z = 9.2 m/s.
  EXPECT_NEAR(c.ship_along, 8.4, 0.05);
  EXPECT_NEAR(c.ship_across, -5.9, 0.05);
  EXPECT_NEAR(c.wind_along, 3.8, 0.05);
  EXPECT_NEAR(c.wind_across, 9.2, 0.05);
  // (2): V = 89.2 m/s, ψ_П = −9.8°.
  const auto f = flight_for_relative_speed(300 / 3.6, c);
  EXPECT_NEAR(f.airspeed, 89.2, 0.05);
  EXPECT_NEAR(f.heading / deg, -9.8, 0.05);
}

TEST(ApproachLine, AirspeedFormIsTheInverseOfTheRelativeSpeedForm) {
  const LineConditions c{6.0, -4.0, 2.0, 7.0};
  const auto f = flight_for_relative_speed(75.0, c);
  const auto g = flight_for_airspeed(f.airspeed, c);  // (3)
  EXPECT_NEAR(g.heading, f.heading, 1e-14);
  EXPECT_NEAR(g.relative_speed, 75.0, 1e-12);
  EXPECT_THROW(flight_for_airspeed(5.0, c), std::invalid_argument);
}
