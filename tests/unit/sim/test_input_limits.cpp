// Issue 12, "Nonsense accepted": what cannot be flown, a duplicated key, a folder for a file, text that is not
// UTF-8 — refused by the loaders (so by `landsim validate` and `landsim run` before anything starts), naming file,
// line and field (docs/scenario-file.md "Physical limits").
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "landsim/sim/aircraft_file.hpp"
#include "landsim/sim/input_error.hpp"
#include "landsim/sim/scenario.hpp"
#include "sim/temp_files.hpp"

using namespace landsim;

namespace {

std::string aircraft_path() { return std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft/b747-100.yaml"; }

// The default scenario with its aircraft path made absolute, so the copy can live anywhere.
std::string base_scenario() {
  return edited(source_file("deploy/scenarios/default.yaml"), "aircraft: ../aircraft/b747-100.yaml",
                "aircraft: " + aircraft_path());
}

// Loaded from a file (as `validate` does) by `load`, it is refused at the line holding `at_line`, naming `field`.
template <class Load>
void expect_file_refused(Load load, const std::string& text, const std::string& field, const std::string& at_line,
                         const std::string& says) {
  const std::string path = write_temp("input.yaml", text);
  try {
    load(path);
    FAIL() << "accepted: " << field;
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(e.line(), line_of(text, at_line)) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

void expect_refused(const std::string& text, const std::string& field, const std::string& at_line,
                    const std::string& says) {
  expect_file_refused([](const std::string& f) { return sim::load_scenario(f); }, text, field, at_line, says);
}

void expect_aircraft_refused(const std::string& text, const std::string& field, const std::string& at_line,
                             const std::string& says) {
  expect_file_refused([](const std::string& f) { return sim::load_aircraft(f); }, text, field, at_line, says);
}

TEST(InputLimits, ATrimBelowTheGround) {
  expect_refused(edited(base_scenario(), "height: 300 m", "height: -300 m"), "initial.trim.height", "height: -300 m",
                 "must be positive");
}

TEST(InputLimits, ATrimWithTheGearInTheGround) {
  // 2 m is above the ground for the centre of mass, but the main gear hangs about 5 m below it.
  expect_refused(edited(edited(base_scenario(), "height: 300 m", "height: 2 m"), "x: -5724 m", "x: -38 m"),
                 "initial.trim", "trim:", "below the ground");
}

TEST(InputLimits, AGivenStateBelowTheGround) {
  const std::string text = edited(source_file("deploy/scenarios/h1.yaml"), "aircraft: ../aircraft/b747-100.yaml",
                                  "aircraft: " + aircraft_path());
  expect_refused(edited(text, "Yg: 862.2 m", "Yg: -862.2 m"), "initial.state", "state:", "below the ground");
}

TEST(InputLimits, FrameBelowOneMicrosecond) {
  expect_refused(edited(base_scenario(), "frame: 0.01 s", "frame: 1e-7 s"), "frame", "frame:", "at least 1 µs");
}

TEST(InputLimits, FrameAboveTheAirframesLimit) {
  expect_refused(edited(base_scenario(), "frame: 0.01 s", "frame: 2 s"), "frame", "frame:", "at most 0.1 s");
}

TEST(InputLimits, EndTimeBeyondADay) {
  expect_refused(edited(base_scenario(), "time: 150 s", "time: 1e300 s"), "end.time", "time: 1e300 s",
                 "at most one day");
}

TEST(InputLimits, APilotAirspeedBeyondTheEnvelope) {
  expect_refused(base_scenario() + "pilot: {airspeed: 1e300 m/s}\n", "pilot.airspeed", "pilot:",
                 "outside the aircraft's envelope 55…130 m/s");
}

TEST(InputLimits, TrimAndAutopilotAirspeedsBeyondTheEnvelope) {
  expect_refused(edited(base_scenario(), "airspeed: 140 kt", "airspeed: 50 m/s"), "initial.trim.airspeed",
                 "airspeed: 50 m/s", "outside the aircraft's envelope");
  expect_refused(base_scenario() + "autopilot: {altitude: 300 m, airspeed: 300 m/s}\n", "autopilot.airspeed",
                 "autopilot:", "outside the aircraft's envelope");
  expect_refused(base_scenario() + "autoland: {vectoring_heading: 0 deg, altitude: 450 m, airspeed: 1000 kt}\n",
                 "autoland.airspeed", "autoland:", "outside the aircraft's envelope");
}

TEST(InputLimits, AnAutopilotAltitudeBelowTheGround) {
  expect_refused(base_scenario() + "autopilot: {altitude: -10 m}\n", "autopilot.altitude", "autopilot:",
                 "must be positive");
}

TEST(InputLimits, ANumberThatOverflowsInSIUnits) {
  expect_refused(edited(base_scenario(), "x: -5724 m", "x: -1e308 nmi"), "initial.trim.x", "x: -1e308 nmi",
                 "not a finite number");
}

TEST(InputLimits, InfinityAndNaNAnywhere) {
  expect_refused(edited(base_scenario(), "speed: 5 m/s", "speed: inf m/s"), "atmosphere.wind.speed", "speed: inf",
                 "not a finite number");
  expect_refused(edited(base_scenario(), "x: -5724 m", "x: nan m"), "initial.trim.x", "x: nan m",
                 "not a finite number");
}

TEST(InputLimits, HugeCountsAreRefusedNotCast) {
  expect_refused(base_scenario() + "output: {every: 1e300}\n", "output.every", "output:", "a whole number");
  expect_refused(edited(base_scenario(), "  wind: {speed: 5 m/s, direction: 90 deg, convention: meteorological}",
                        "  turbulence: {intensity: light, seed: 1e300}"),
                 "atmosphere.turbulence.seed", "turbulence:", "a whole number");
}

// yaml-cpp keeps both of a duplicated key and a lookup finds the first: the second was silently dropped.
TEST(InputLimits, ADuplicatedKeyInTheScenario) {
  const std::string text = edited(base_scenario(), "    height: 300 m\n", "    height: 300 m\n    height: -300 m\n");
  expect_refused(text, "initial.trim.height", "height: -300 m", "given twice");
}

TEST(InputLimits, ADuplicatedKeyAtTheTopAndInAList) {
  expect_refused(base_scenario() + "frame: 0.02 s\n", "frame", "frame: 0.02 s", "given twice");
  const std::string text = edited(source_file("deploy/scenarios/shared_world.yaml"),
                                  "aircraft: ../aircraft/b747-100.yaml", "aircraft: " + aircraft_path());
  expect_refused(edited(text, "pilot: {airspeed: 72 m/s}", "pilot: {airspeed: 72 m/s, airspeed: 80 m/s}"),
                 "vehicles[0].pilot.airspeed", "airspeed: 80 m/s", "given twice");
}

TEST(InputLimits, ADuplicatedKeyInTheAircraftFile) {
  expect_aircraft_refused(edited(source_file("deploy/aircraft/b747-100.yaml"), "  span: 195.68 ft",
                                 "  span: 195.68 ft\n  span: 100 ft"),
                          "geometry.span", "span: 100 ft", "given twice");
}

TEST(InputLimits, AnAircraftEnvelopeBeyondMachOne) {
  expect_aircraft_refused(edited(source_file("deploy/aircraft/b747-100.yaml"), "airspeed_max: 130 m/s",
                                 "airspeed_max: 1e300 m/s"),
                          "validity.airspeed_max", "airspeed_max:", "at most 340 m/s");
}

TEST(InputLimits, AnAircraftPathThatIsAFolder) {
  const std::string text = edited(base_scenario(), "aircraft: " + aircraft_path(),
                                  "aircraft: " + std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft");
  expect_refused(text, "aircraft", "aircraft:", "is a folder, not a file");
}

TEST(InputLimits, AnAircraftFileThatCannotBeRead) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
  const std::string unreadable = write_temp("unreadable.yaml", source_file("deploy/aircraft/b747-100.yaml"));
  std::filesystem::permissions(unreadable, std::filesystem::perms::none);
  expect_refused(edited(base_scenario(), "aircraft: " + aircraft_path(), "aircraft: " + unreadable), "aircraft",
                 "aircraft:", "cannot be read");
}

TEST(InputLimits, ANameThatIsNotUtf8) {
  const std::string text = edited(source_file("deploy/scenarios/shared_world.yaml"),
                                  "aircraft: ../aircraft/b747-100.yaml", "aircraft: " + aircraft_path());
  const auto at = text.find("name: ");
  ASSERT_NE(at, std::string::npos);
  std::string bad = text;
  bad.insert(at + 6, "\xff\xfe");
  const std::string line_text = bad.substr(bad.rfind('\n', at) + 1, bad.find('\n', at) - bad.rfind('\n', at) - 1);
  expect_refused(bad, "vehicles[0].name", line_text, "not UTF-8");
}

TEST(InputLimits, ValidUtf8IsKept) {
  const std::string text = edited(source_file("deploy/scenarios/shared_world.yaml"),
                                  "aircraft: ../aircraft/b747-100.yaml", "aircraft: " + aircraft_path());
  const auto at = text.find("name: ");
  ASSERT_NE(at, std::string::npos);
  std::string named = text;
  named.insert(at + 6, "Ил-62 ✈ ");
  const sim::Scenario s = sim::parse_scenario(named, "scenario.yaml");
  EXPECT_EQ(s.vehicles[0].name.rfind("Ил-62 ✈ ", 0), 0u) << s.vehicles[0].name;
}

TEST(InputLimits, OverlongAndSurrogateUtf8AreRefused) {
  for (const std::string bytes : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"}) {
    try {
      sim::parse_scenario(edited(base_scenario(), "description: trimmed", "description: a" + bytes + "b"),
                          "scenario.yaml");
      FAIL() << "accepted bytes of length " << bytes.size();
    } catch (const sim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not UTF-8"), std::string::npos) << e.what();
    }
  }
}

TEST(InputLimits, AKeyThatIsNotAWord) {
  try {
    sim::parse_scenario(base_scenario() + "? [a, b]\n: 1\n", "scenario.yaml");
    FAIL();
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a key must be a word"), std::string::npos) << e.what();
  }
}

// Anchors and aliases still share blocks (docs/scenario-file.md), and an alias of its own mapping does not loop.
TEST(InputLimits, AliasesShareBlocksAndCannotLoop) {
  const auto s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/demo.yaml");
  EXPECT_EQ(s.vehicles.size(), 4u);
  EXPECT_THROW(sim::parse_scenario(base_scenario() + "model: &m {gyroscopic: *m}\n", "scenario.yaml"),
               sim::InputError);
}

}  // namespace
