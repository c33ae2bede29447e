// The distributed runtime (the runtime issue's "done when"): determinism against the in-process runner, the
// shared world, bad input refused before anything starts.
#include <gtest/gtest.h>

#include <cmath>
#include <chrono>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "harness.hpp"
#include "landsim/sim/scenario.hpp"

using namespace harness;

namespace {

// The shared-world scenario shortened to `seconds`.
std::string shared_world(const std::string& dir, double seconds) { return scenario_copy(dir, "shared_world.yaml", seconds); }

TEST(Distributed, GivesBitForBitTheInProcessStateHistories) {
  const std::string dir = temp_dir();
  const std::string file = shared_world(dir, 15);
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/distributed", "--quiet"}, &out, dir), 0) << out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &out, dir), 0) << out;
  for (int v = 1; v <= 4; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    const auto a = read_file(dir + "/distributed" + name), b = read_file(dir + "/in-process" + name);
    EXPECT_GT(lines(dir + "/in-process" + name).size(), 1500u);
    EXPECT_TRUE(a == b) << "vehicle " << v << ": the distributed and in-process histories differ";
  }
}

// Runs one scenario file distributed and in-process into dir: vehicle 1's histories equal, ended by touchdown.
void expect_equal_histories_to_touchdown_of(const std::string& file, const std::string& dir) {
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/distributed", "--quiet"}, &out, dir), 0) << out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &out, dir), 0) << out;
  const auto a = read_file(dir + "/distributed/vehicle_1.csv"), b = read_file(dir + "/in-process/vehicle_1.csv");
  EXPECT_TRUE(a == b) << file << ": the distributed and in-process histories differ";
  EXPECT_NE(read_file(dir + "/distributed/summary.json").find("\"end\": \"touchdown\""), std::string::npos);
}

void expect_equal_histories_to_touchdown(const std::string& name, const std::string& dir) {
  expect_equal_histories_to_touchdown_of(scenario(name), dir);
}

TEST(Distributed, GivesBitForBitTheInProcessHistoryThroughTouchdown) {
  // The default approach flown to touchdown (88 s): the touchdown state is found inside the last frame.
  expect_equal_histories_to_touchdown("default.yaml", temp_dir());
}

TEST(Distributed, SharedWorldGivesEveryVehicleTheSameFieldAtTheSamePlaceAndTime) {
  const std::string dir = temp_dir();
  const std::string file = shared_world(dir, 10);
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--quiet"}, &out, dir), 0) << out;
  // One field, evaluated here from the scenario alone, against what each vehicle was given by the
  // atmosphere service (air_data.csv) at its recorded position and time (vehicle_state.csv).
  const landsim::sim::Scenario s = landsim::sim::load_scenario(file);
  std::map<std::pair<int, long>, std::vector<double>> position;
  for (const auto& l : lines(dir + "/run/vehicle_state.csv")) {
    const auto f = fields(l);
    if (f[0] == "vehicle") continue;
    position[{std::stoi(f[0]), std::stol(f[1])}] = {std::stod(f[12]), std::stod(f[13]), std::stod(f[14]), std::stod(f[2])};
  }
  std::map<int, int> checked;
  double gust = 0;  // the largest departure from the mean wind: the turbulence is on
  for (const auto& l : lines(dir + "/run/air_data.csv")) {
    const auto f = fields(l);
    if (f[0] == "vehicle") continue;
    const auto& p = position.at({std::stoi(f[0]), std::stol(f[1])});
    const Eigen::Vector3d expected = s.atmosphere.wind.at({p[0], p[1], p[2]}, p[3]);
    const Eigen::Vector3d got(std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
    ASSERT_EQ(got, expected) << l;
    gust = std::max(gust, (got - s.atmosphere.wind.at({p[0], 300.0, p[2]}, 0.0)).norm());
    ++checked[std::stoi(f[0])];
  }
  ASSERT_EQ(checked.size(), 4u);
  EXPECT_GT(gust, 1.0);
  // 1001 frames, and the air at the trim point (step −1) that the plant trims in (docs/topic-contract.md)
  for (const auto& [v, n] : checked) EXPECT_EQ(n, 1002) << "vehicle " << v;
  // And the ship was there, every step.
  EXPECT_EQ(lines(dir + "/run/ship_state.csv").size(), 1002u);
  // No sample lost on the way to the recorder (it reports a gap, the start included, as an event).
  EXPECT_EQ(read_file(dir + "/run/events.csv").find("sequence_gap"), std::string::npos);
}

// The automatic landing (docs/specification.md §5–§7) flown by the autopilot service: the same history as in-process,
// and its mode transitions published as events, in the order of a real autoland.
TEST(Distributed, AutolandGivesTheInProcessHistoryAndReportsItsModes) {
  const std::string dir = temp_dir();
  expect_equal_histories_to_touchdown("autoland.yaml", dir);
  const std::string events = read_file(dir + "/distributed/events.csv");
  const auto capture = events.find("vectoring -> localizer_capture"), glideslope = events.find("localizer_capture -> glideslope"),
             flare = events.find("glideslope -> flare");
  ASSERT_NE(capture, std::string::npos) << events;
  ASSERT_NE(glideslope, std::string::npos) << events;
  ASSERT_NE(flare, std::string::npos) << events;
  EXPECT_LT(capture, glideslope);
  EXPECT_LT(glideslope, flare);
}

// docs/specification.md §13: the pilot service beside the autopilot — the same history as in-process through the
// takeover; the pilot's controls on the topic at every step (not engaged before the takeover, engaged after), the
// takeover an event.
TEST(Distributed, APilotTakeoverGivesTheInProcessHistory) {
  const std::string dir = temp_dir();
  expect_equal_histories_to_touchdown("takeover.yaml", dir);
  EXPECT_NE(read_file(dir + "/distributed/events.csv").find("takeover"), std::string::npos);
  long pilot_before = 0, pilot_after = 0, autopilot_after = 0;
  for (const auto& l : lines(dir + "/distributed/controls.csv")) {
    const auto f = fields(l);
    if (f[0] == "vehicle") continue;
    if (f[7] == "pilot") ++(f[8] == "1" ? pilot_after : pilot_before);
    if (f[7] == "autopilot" && f[8] == "1") ++autopilot_after;
  }
  EXPECT_GT(pilot_before, 10000);  // he watched the whole approach
  EXPECT_GT(pilot_after, 100);     // and flew the last 60 m
  EXPECT_GT(autopilot_after, 10000);
}

// Issue 17: the pilot takes over at the glideslope capture and flies the §11 regulator, landsim-trajopt solving his
// plan from the state of that step (pilot_regulator): the in-process history bit for bit to the end of the flight.
TEST(Distributed, APilotFlyingTheRegulatorFromTheCaptureGivesTheInProcessHistory) {
  const std::string dir = temp_dir();
  std::string text = read_file(scenario_copy(dir, "takeover.yaml"));
  text.replace(text.find("takeover: {height: 60 m}"), 24, "takeover: {mode: glideslope}");
  text.replace(text.find("  airspeed: 140 kt\ntakeover"), 18, "  airspeed: 140 kt\n  capture: regulator\n");
  const std::string file = dir + "/regulator.yaml";
  std::ofstream(file) << text;
  expect_equal_histories_to_touchdown_of(file, dir);
  EXPECT_NE(read_file(dir + "/distributed/pilot.log").find("regulator plan"), std::string::npos);
}

// issue 13: a misaligned ILS and a loading reach the autopilot, pilot and trajopt services through the scenario file
// each loads (docs/scenario-file.md "ILS", "Loading"): the anthropocentric takeover flies the in-process history.
TEST(Distributed, ABiasedIlsAndALoadingGiveTheInProcessHistory) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "takeover.yaml");
  std::ofstream(file, std::ios::app) << "ils: {glideslope_angle: 3.1 deg, localizer_offset: 0.1 deg, glideslope_offset: 0.1 deg}\n"
                                        "loading: {mass: 540000 lb, cg: 27}\n";
  expect_equal_histories_to_touchdown_of(file, dir);
}

// docs/specification.md §14: three aircraft onto the moving ship's line, the ship a service of its own: every history
// as in-process. The deck landing (docs/ship-landing.md): the ship approach's program, the hand-over on the line and
// the autoland in the deck's axes, with the ship service in the world — three variants, the pilot taking over in one.
TEST(Distributed, AShipLandingGivesTheInProcessHistoriesAndLandsOnTheDeck) {
  const std::string dir = temp_dir();
  std::string out;
  const std::string file = scenario("ship_landing.yaml");
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/distributed", "--quiet"}, &out, dir), 0) << out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &out, dir), 0) << out;
  for (int v = 1; v <= 3; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_TRUE(read_file(dir + "/distributed" + name) == read_file(dir + "/in-process" + name)) << name;
  }
  const nlohmann::json summary = read_json(dir + "/distributed/summary.json"),
                       in_process = read_json(dir + "/in-process/summary.json");
  // docs/specification.md §15 over the approach: the recorder's monitor sees what the in-process runner's does.
  ASSERT_EQ(summary["vehicles"].size(), 3u) << summary.dump(2);
  for (std::size_t v = 0; v < 3; ++v)
    EXPECT_EQ(summary["vehicles"][v]["approach"], in_process["vehicles"][v]["approach"]) << "vehicle " << v + 1;
  EXPECT_EQ(landed_within_tolerances(summary, "deck"), 3) << summary.dump(2);
  // Each autoland starts on the line: its first mode change is the hand-over from the ship approach.
  EXPECT_EQ(count(read_file(dir + "/distributed/events.csv"), "vectoring -> localizer_capture"), 3u);
}

// Issue 17: the deck in sea state 4. The plant reads the ship's topic for the deck's surface (the topology's row:
// the ship's batches to the plant when a vehicle lands on a deck in a seaway), and the flight is the in-process one
// bit for bit; the summary judges each touchdown against the moving deck.
TEST(Distributed, ADeckLandingInSeaStateFourGivesTheInProcessHistories) {
  const std::string dir = temp_dir();
  std::string out, in_out;
  const std::string file = scenario("ship_landing_sea_state_4.yaml");
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/distributed", "--quiet"}, &out, dir), 0) << out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process", "--quiet"}, &in_out, dir), 0) << in_out;
  for (int v = 1; v <= 3; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_TRUE(read_file(dir + "/distributed" + name) == read_file(dir + "/in-process" + name)) << name;
  }
  EXPECT_EQ(landed_within_tolerances(read_json(dir + "/distributed/summary.json"), "deck"), 3);
  EXPECT_EQ(count(out, "on the moving deck: sink"), 3u) << out;
  // The deck's line of each touchdown is the same in both: the relative sink and pitch came over the summary topic.
  const auto deck_lines = [](const std::string& text) {
    std::string lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
      if (l.find("on the moving deck") != std::string::npos) lines += l + "\n";
    return lines;
  };
  EXPECT_EQ(deck_lines(out), deck_lines(in_out));
  // The ship publishes its motion: ship_state.csv's heave is not zero.
  const auto rows = lines(dir + "/distributed/ship_state.csv");
  ASSERT_GT(rows.size(), 100u);
  EXPECT_NE(rows[0].find("heave,pitch,roll"), std::string::npos) << rows[0];
  EXPECT_NE(fields(rows[100])[10], "0") << rows[100];
}

// A run paced in real time whose last vehicle touches down, with a ship in the world: the touchdown state inside
// frame k carries step k + 1, the last grant is k, and the ship, which steps at the grants, stops at k. The recorder
// waited for a ship state of step k + 1 that never came, and the run failed 20 s later with "the recorder did not
// finish in time" (exit 4; 3 of 3 before the fix, found through a paced make demo). 15 m above the runway, 3 s.
TEST(Distributed, APacedRunWithAShipEndsAtItsLastTouchdown) {
  const std::string dir = temp_dir();
  std::string text = read_file(scenario_copy(dir, "default.yaml"));
  text = std::regex_replace(text, std::regex("height: 300 m"), "height: 15 m");
  text = std::regex_replace(text, std::regex("x: -5724 m"), "x: -286 m");
  text += "ship: {x: 2000 m, z: 500 m, course: 10 deg, speed: 12 m/s, drift: 2 deg, approach_bearing: -9 deg}\n";
  const std::string file = dir + "/near_touchdown.yaml";
  std::ofstream(file) << text;
  std::string out;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--realtime", "1", "--quiet"}, &out, dir), 0) << out;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(read_file(dir + "/run/summary.json").find("\"end\": \"touchdown\""), std::string::npos);
  EXPECT_LT(wall, 15.0) << "the run ended, but only after waiting for its recorder";
}

TEST(Distributed, AnInvalidScenarioIsRefusedBeforeAnyProcessStarts) {
  const std::string dir = temp_dir();
  std::string text = read_file(scenario("shared_world.yaml"));
  text.replace(text.find("aircraft: ../aircraft/"), 22, "aircraft: " + std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft/");
  text.replace(text.find("speed: 12 m/s"), 13, "speed: 12 furlong");
  const std::string bad = dir + "/bad.yaml";
  std::ofstream(bad) << text;
  const int line = [&] {
    std::istringstream in(text);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
      if (l.find("furlong") != std::string::npos) return n;
    return -1;
  }();
  for (const auto& argv : {std::vector<std::string>{bin("landsim"), "validate", bad},
                           std::vector<std::string>{bin("landsim"), "run", bad, "--out", dir + "/run"}}) {
    std::string out;
    EXPECT_EQ(run(argv, &out, dir), 2) << out;
    EXPECT_NE(out.find(bad + ":" + std::to_string(line) + ": field 'ship.speed'"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(dir + "/run")) << "a run folder was started";
  }
}

}  // namespace
