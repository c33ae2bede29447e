// docs/specification.md §13: sim::desired_trajectory — what an anthropocentric vehicle's autoland flies, solved once
// per run (by landsim-trajopt, or by the in-process runner): the pilot's flare, and on a runway his capture (the given
// one when the vehicle carries it, so the takeover study's runs solve none). The §11 solution itself is tested in
// test_anthropocentric_capture.cpp, the service's answer against this function in tests/integration/test_trajopt.cpp.
#include <gtest/gtest.h>

#include <stdexcept>

#include "landsim/sim/desired_trajectory.hpp"

using namespace landsim;

namespace {

sim::Scenario scenario(const std::string& name) {
  return sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/" + name);
}

TEST(DesiredTrajectory, OnARunwayTheGivenCaptureIsFlownWithThePilotsFlare) {
  const sim::Scenario s = scenario("demo.yaml");
  sim::Vehicle v = s.vehicle(1);
  ASSERT_TRUE(v.anthropocentric && !v.lands_on_deck()) << v.name;
  v.pilot_capture = control::CapturePath{{-9000, -7000}, {450, 400}, {-0.03, -0.02}};
  const sim::DesiredTrajectory d = sim::desired_trajectory(s, v);
  EXPECT_TRUE(d.flare == sim::anthropocentric_flare(s, v).law);
  EXPECT_EQ(d.flare.height, v.pilot->flare_law.height);  // his H_opt, his thrust law
  EXPECT_EQ(d.flare.thrust, v.pilot->flare_law.thrust);
  ASSERT_TRUE(d.capture);
  EXPECT_TRUE(*d.capture == *v.pilot_capture);
}

TEST(DesiredTrajectory, OnTheDeckThereIsNoCaptureAndTheFlareIsFlownInTheNominalAir) {
  const sim::Scenario s = scenario("ship_landing.yaml");
  sim::Vehicle v = s.vehicle(2);
  ASSERT_TRUE(v.anthropocentric && v.lands_on_deck()) << v.name;
  const sim::DesiredTrajectory d = sim::desired_trajectory(s, v);
  EXPECT_FALSE(d.capture);
  EXPECT_TRUE(d.flare == sim::anthropocentric_flare(s, v).law);
  v.nominal_wind.x() -= 2.0;  // another ship's air over the deck: another touchdown sink of his flare
  EXPECT_NE(sim::desired_trajectory(s, v).flare.touchdown_sink_rate, d.flare.touchdown_sink_rate);
}

TEST(DesiredTrajectory, AConventionalAutolandHasNone) {
  const sim::Scenario s = scenario("demo.yaml");
  EXPECT_THROW(sim::desired_trajectory(s, s.vehicle(3)), std::invalid_argument);
}

}  // namespace
