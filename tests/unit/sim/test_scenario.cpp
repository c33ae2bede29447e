// Scenario files: refused before anything runs, naming file, line and field.
#include <gtest/gtest.h>
#include <unistd.h>

#include "landsim/core/units.hpp"
#include "landsim/sim/input_error.hpp"
#include "landsim/sim/scenario.hpp"
#include "sim/temp_files.hpp"

using namespace landsim;

namespace {

// The default scenario with its aircraft path made absolute, so the copy can live anywhere.
std::string base_scenario() {
  return edited(source_file("deploy/scenarios/default.yaml"), "aircraft: ../aircraft/b747-100.yaml",
                "aircraft: " + std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft/b747-100.yaml");
}

void expect_refused(const std::string& text, const std::string& field, const std::string& says) {
  const std::string path = write_temp("scenario.yaml", text);
  try {
    sim::load_scenario(path);
    FAIL() << "accepted: " << field;
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(Scenario, TheDefaultScenarioLoadsAndTrims) {
  const auto s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/default.yaml");
  ASSERT_EQ(s.vehicles.size(), 1u);
  EXPECT_EQ(s.vehicles[0].configuration, "landing_flaps30");
  EXPECT_DOUBLE_EQ(s.frame, 0.01);
  EXPECT_NEAR(s.vehicles[0].initial_state[kYg], 300.0, 1e-12);
  EXPECT_GT(s.vehicles[0].initial_controls[kThrottle], 0.0);
}

TEST(Scenario, UnknownKey) { expect_refused(base_scenario() + "colour: blue\n", "colour", "unknown key"); }

TEST(Scenario, MissingEnd) {
  expect_refused(edited(base_scenario(), "end:\n  time: 150 s\n  touchdown: true\n", ""), "end", "missing");
}

TEST(Scenario, UnknownConfiguration) {
  expect_refused(edited(base_scenario(), "configuration: landing_flaps30", "configuration: flaps45"),
                 "configuration", "no configuration 'flaps45'");
}

TEST(Scenario, WrongUnitInsideTheTrim) {
  expect_refused(edited(base_scenario(), "height: 300 m", "height: 300 kt"), "initial.trim.height", "is a speed");
}

TEST(Scenario, ATrimThatCannotBeFlown) {
  expect_refused(edited(base_scenario(), "flight_path: -3 deg", "flight_path: 20 deg"), "initial.trim",
                 "outside 0…1");
}

TEST(Scenario, AMissingAircraftFile) {
  expect_refused(edited(base_scenario(), "/deploy/aircraft/b747-100.yaml", "/deploy/aircraft/none.yaml"),
                 "aircraft", "does not exist");
}

TEST(Scenario, BadWindConvention) {
  expect_refused(edited(base_scenario(), "convention: meteorological", "convention: nautical"),
                 "atmosphere.wind.convention", "not one of");
}

TEST(Scenario, ControlTimesMustIncrease) {
  expect_refused(base_scenario() + "controls:\n  - {t: 5 s, dB: 1 deg}\n  - {t: 2 s, dB: 0 deg}\n", "controls[1].t",
                 "must increase");
}

TEST(Scenario, AnErrorInTheAircraftFileNamesThatFile) {
  const std::string aircraft =
      write_temp("bad-aircraft.yaml", edited(source_file("deploy/aircraft/b747-100.yaml"), "mass: 564032 lb",
                                             "mass: 564032 lbf"));
  const std::string text = edited(source_file("deploy/scenarios/default.yaml"), "aircraft: ../aircraft/b747-100.yaml",
                                  "aircraft: " + aircraft);
  try {
    sim::load_scenario(write_temp("scenario.yaml", text));
    FAIL();
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), aircraft);
    EXPECT_EQ(e.field(), "mass");
  }
}

TEST(Scenario, TolerancesReplaceTheirDefaults) {
  const std::string path = write_temp("scenario.yaml", base_scenario() + "tolerances: {max_sink: 1.8 m/s, max_bank: 4 deg}\n");
  const auto s = sim::load_scenario(path);
  EXPECT_DOUBLE_EQ(s.tolerances.max_sink, 1.8);
  EXPECT_NEAR(s.tolerances.max_bank, 4 * units::kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(s.tolerances.max_past_threshold, sim::TouchdownTolerances{}.max_past_threshold);
}

TEST(Scenario, ATouchdownZoneThatIsEmpty) {
  expect_refused(base_scenario() + "tolerances: {min_past_threshold: 900 m}\n", "tolerances.max_past_threshold",
                 "must exceed");
}

TEST(Scenario, ANegativeSinkLimit) {
  expect_refused(base_scenario() + "tolerances: {max_sink: -1 m/s}\n", "tolerances.max_sink", "positive");
}

TEST(Scenario, ATakeoverNeedsAPilot) {
  expect_refused(base_scenario() + "takeover: {height: 10 m}\n", "takeover", "needs a 'pilot'");
}

TEST(Scenario, APilotOutsideTheSeedsRanges) {
  expect_refused(base_scenario() + "pilot:\n  glideslope: {T1: 0.7 s}\n", "pilot.glideslope", "T1 = 0.7 s is outside");
}

TEST(ControlScript, InterpolatesAndHolds) {
  sim::ControlScript s;
  s.times = {1.0, 3.0};
  Controls a = Controls::Zero(), b = Controls::Zero();
  b[kElevator] = 0.02;
  s.increments = {a, b};
  EXPECT_DOUBLE_EQ(s.at(0.0)[kElevator], 0.0);
  EXPECT_DOUBLE_EQ(s.at(2.0)[kElevator], 0.01);
  EXPECT_DOUBLE_EQ(s.at(9.0)[kElevator], 0.02);
}

}  // namespace

namespace {

// ship_landing.yaml with its aircraft path made absolute.
std::string ship_landing() {
  return edited(source_file("deploy/scenarios/ship_landing.yaml"), "aircraft: ../aircraft/b747-100.yaml",
                "aircraft: " + std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft/b747-100.yaml");
}

}  // namespace

TEST(Scenario, ADeckLandingsAltitudeIsTheLines) {
  expect_refused(edited(ship_landing(), "{vectoring_heading: 0 deg, altitude: 300 m, airspeed: 140 kt, flare_height",
                        "{vectoring_heading: 0 deg, altitude: 450 m, airspeed: 140 kt, flare_height"),
                 "vehicles[0].autoland.altitude", "must equal the ship_approach's");
}

TEST(Scenario, TheAlongLimitIsBeforeTheTouchdownPoint) {
  expect_refused(edited(ship_landing(), "along_limit: -9000 m", "along_limit: 500 m"),
                 "vehicles[0].ship_approach.along_limit", "must be negative");
}

TEST(Scenario, ADeckLandingNeedsTheDeckAtHeightZero) {
  expect_refused(edited(ship_landing(), "  z: 0 m\n  course: 0 deg", "  z: 0 m\n  height: 20 m\n  course: 0 deg"),
                 "ship.height", "needs it at 0 m");
}

TEST(Scenario, APilotOnTheShipApproachNeedsAnAutolandToTakeOverFrom) {
  std::string text = edited(ship_landing(), "    autoland: *anthropocentric\n    pilot: *pilot\n    takeover: {height: 26.2 m}",
                            "    pilot: *pilot");
  expect_refused(text, "vehicles[2].pilot", "give an 'autoland'");
}

// Issue 17: the flare along the pilot's own path is the anthropocentric autoland's (docs/pilot-landing.md).
TEST(Scenario, TheFlareShapeOfThePilotsPathNeedsTheAnthropocentricAutoland) {
  expect_refused(edited(ship_landing(), "flare_height: 15 m, flare_thrust: R2}",
                        "flare_height: 15 m, flare_thrust: R2, flare_shape: pilot_path}"),
                 "vehicles[0].autoland.flare_shape", "the anthropocentric autoland's");
  expect_refused(edited(ship_landing(), "desired_trajectory: anthropocentric}",
                        "desired_trajectory: anthropocentric, flare_shape: spline}"),
                 "vehicles[1].autoland.flare_shape", "not one of");
  const sim::Scenario s = sim::load_scenario(write_temp(
      "scenario.yaml", edited(ship_landing(), "desired_trajectory: anthropocentric}",
                              "desired_trajectory: anthropocentric, flare_shape: pilot_path}")));
  EXPECT_FALSE(s.vehicle(1).pilot_flare_path);
  EXPECT_TRUE(s.vehicle(2).pilot_flare_path);
}

TEST(Scenario, ADeckLandingNeedsTheDecksOwnTolerances) {
  std::string text = ship_landing();
  text.erase(text.find("tolerances: {"), text.find("end: {") - text.find("tolerances: {"));
  expect_refused(text, "tolerances", "give the deck's touchdown tolerances");
}

TEST(Scenario, ADeckLandersNominalAirIsTheShipsMotionOverTheDeck) {
  const sim::Scenario s = sim::load_scenario(write_temp("scenario.yaml", ship_landing()));
  // 12 m/s on the track 0° + 2° drift (to port), the line 9° to port of the centreline: the ship moves 7° to the
  // line's right, so the still air comes 11.91 m/s down the line and 1.46 m/s from its right (towards −Z).
  const Eigen::Vector3d w = s.vehicles[0].nominal_wind;
  EXPECT_NEAR(w.x(), -12.0 * std::cos(7.0 * units::kDeg), 1e-9);
  EXPECT_NEAR(w.z(), -12.0 * std::sin(7.0 * units::kDeg), 1e-9);
  EXPECT_TRUE(s.vehicles[0].lands_on_deck());
}

// Issue 17: the ship's seaway (docs/ship-landing.md "Deck motion"), refused with file, line and field.
TEST(Scenario, ASeawayNeedsAKnownSeaStateOrItsHeightAndPeriod) {
  const std::string at = "  approach_bearing: 9 deg";
  expect_refused(edited(ship_landing(), at, at + "\n  seaway: {sea_state: 9}"), "ship.seaway.sea_state", "a sea state");
  expect_refused(edited(ship_landing(), at, at + "\n  seaway: {heading: 180 deg}"), "ship.seaway", "give 'sea_state'");
  expect_refused(edited(ship_landing(), at, at + "\n  seaway: {significant_height: 2 m}"), "ship.seaway.peak_period",
                 "peak period");
  expect_refused(edited(ship_landing(), at, at + "\n  seaway: {sea_state: 4, swell: 1}"), "ship.seaway.swell", "");
  const sim::Scenario s = sim::load_scenario(write_temp("scenario.yaml", edited(ship_landing(), at, at + "\n  seaway: {sea_state: 5, seed: 3}")));
  ASSERT_TRUE(s.ship->motion);
  EXPECT_DOUBLE_EQ(s.ship->motion->seaway().sea.significant_height, 3.25);
  EXPECT_DOUBLE_EQ(s.ship->motion->seaway().sea.peak_period, 9.7);
  EXPECT_EQ(s.ship->motion->seaway().seed, 3u);
}
