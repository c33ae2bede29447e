// Every service lives on its topics (issue 11, docs/topic-contract.md): a service of the run replaced by one started
// by hand from another scenario file, and the flight follows that service — every vehicle's history equals, bit for
// bit, the in-process run of the scenario the replacement was started with. And the autopilot replaced by a program
// of someone else's: the Cyclone DDS autopilot of tests/interop (docs/runtime.md, "Replacing a service").
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "harness.hpp"
#include "landsim/dds/participant.hpp"

using namespace harness;

namespace {

// Runs `file` distributed on a domain of its own with `role` replaced by a landsim-<role> started by hand from
// `replacement`, and in process from `replacement`; every vehicle's history must be equal.
void expect_the_flight_follows_the_replacement(const std::string& file, const std::string& replacement,
                                               const std::string& role, int vehicles, const std::string& dir) {
  const int domain = landsim::dds::reserve_domain();  // held by this test process
  Process run = start({bin("landsim"), "run", file, "--out", dir + "/distributed", "--domain", std::to_string(domain),
                       "--without", role, "--quiet"},
                      dir + "/landsim.txt");
  Process own = start({bin("landsim-" + role), "--domain", std::to_string(domain), "--scenario", replacement, "--name", role},
                      dir + "/" + role + "-by-hand.txt");
  const int code = run.wait_for(280);
  ASSERT_EQ(code, 0) << run.output() << "\n" << own.output();
  std::string out;
  ASSERT_EQ(harness::run({bin("landsim"), "run", "--in-process", replacement, "--out", dir + "/in-process"}, &out, dir), 0)
      << out;
  for (int v = 1; v <= vehicles; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_GT(lines(dir + "/in-process" + name).size(), 100u);
    EXPECT_TRUE(read_file(dir + "/distributed" + name) == read_file(dir + "/in-process" + name))
        << "vehicle " << v << ": the run did not follow the " << role << " started by hand";
  }
}

TEST(Swap, TheShipStartedByHandIsTheShipTheAircraftLandOn) {
  const std::string dir = temp_dir();
  // 500 s: the faster ship takes the last variant longer to catch.
  const std::pair<std::string, std::string> longer{"end: {time: 400 s", "end: {time: 500 s"};
  const std::string file = edited_copy("ship_landing.yaml", dir, "ship_landing.yaml", {longer});
  // The same world but a ship that sails 25° to port of the original course and 2 m/s faster.
  const std::string moved = edited_copy("ship_landing.yaml", dir, "ship_moved.yaml",
                                        {{"course: 0 deg", "course: 25 deg"}, {"speed: 12 m/s", "speed: 14 m/s"}, longer});
  expect_the_flight_follows_the_replacement(file, moved, "ship", 3, dir);
  const nlohmann::json summary = read_json(dir + "/distributed/summary.json");
  EXPECT_EQ(landed_within_tolerances(summary, "deck"), 3) << summary.dump(2);
}

TEST(Swap, TheAtmosphereStartedByHandIsTheAirTheAircraftFly) {
  const std::string dir = temp_dir();
  // The shared world shortened to 10 s: four vehicles, turbulence, a ship.
  const std::vector<std::pair<std::string, std::string>> shorter{{"  time: 60 s", "  time: 10 s"}};
  const std::string file = edited_copy("shared_world.yaml", dir, "shared_world.yaml", shorter);
  auto other = shorter;
  other.push_back({"seed: 44", "seed: 45"});           // another turbulence field
  other.push_back({"speed: 10 kt", "speed: 20 kt"});   // and another mean wind
  const std::string windier = edited_copy("shared_world.yaml", dir, "shared_world_windier.yaml", other);
  expect_the_flight_follows_the_replacement(file, windier, "atmosphere", 4, dir);
  // Not a vacuous equality: in the run's own atmosphere every vehicle flies otherwise.
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/own-air"}, &out, dir), 0) << out;
  for (int v = 1; v <= 4; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_FALSE(read_file(dir + "/own-air" + name) == read_file(dir + "/distributed" + name)) << name;
  }
}

// The index of column `name` in a CSV header line.
std::size_t column(const std::string& header, const std::string& name) {
  const auto f = fields(header);
  return static_cast<std::size_t>(std::find(f.begin(), f.end(), name) - f.begin());
}

// Issue 11, "Autopilot swapped": the Cyclone program (C, idlc types) in landsim-autopilot's place answers each state
// with the trim controls plus 1 deg of elevator from 5 s; deploy/scenarios/elevator_step.yaml scripts that step open
// loop in process.
TEST(Swap, ACycloneAutopilotFliesTheInProcessOpenLoopHistoryBitForBit) {
  const std::string dir = temp_dir(), run_dir = dir + "/distributed";
  const std::string file = scenario("elevator_step.yaml");
  const std::string domain = std::to_string(landsim::dds::reserve_domain());  // held by this test process
  setenv("CYCLONEDDS_URI", cyclone_uri().c_str(), 1);
  std::filesystem::create_directories(run_dir);  // the recorder writes into it
  // `landsim run --attach` with every role started by hand: each stops on the run's stop grant (and a Process still
  // running when the test ends, passed or failed, is killed).
  const auto service = [&](const std::string& name, const std::vector<std::string>& more) {
    std::vector<std::string> argv{bin("landsim-" + name), "--domain", domain, "--scenario", file, "--name", name};
    argv.insert(argv.end(), more.begin(), more.end());
    return start(argv, dir + "/" + name + ".log");
  };
  Process plant = service("plant", {}), atmosphere = service("atmosphere", {});
  Process recorder = service("recorder", {"--out", run_dir});
  Process autopilot = start({bin("landsim-cyclone-autopilot"), domain}, dir + "/cyclone-autopilot.log");
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", run_dir, "--attach", "--domain", domain, "--quiet"}, &out, dir), 0)
      << out << "\ncyclone autopilot: " << autopilot.output();
  for (Process* p : {&plant, &atmosphere, &recorder, &autopilot}) EXPECT_EQ(p->wait_for(10), 0) << p->output();
  EXPECT_NE(autopilot.output().find("stop granted"), std::string::npos) << autopilot.output();

  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &out, dir), 0) << out;
  EXPECT_TRUE(read_file(run_dir + "/vehicle_1.csv") == read_file(dir + "/in-process/vehicle_1.csv"))
      << "the Cyclone autopilot's history and the in-process open-loop run differ";

  // Every control on the topic is the Cyclone program's (no landsim-autopilot ran), and the step is in the history:
  // δB is the trim's before 5 s and 1 deg more from 5 s on.
  for (const auto& l : lines(run_dir + "/controls.csv"))
    if (l.rfind("vehicle,", 0) != 0) {
      ASSERT_EQ(fields(l)[7], "autopilot") << l;
    }
  const auto rows = lines(run_dir + "/vehicle_1.csv");
  ASSERT_EQ(rows.size(), 1502u);  // header, steps 0…1500
  const std::size_t t = column(rows[0], "t"), dB = column(rows[0], "dB");
  const std::string trim = fields(rows[1])[dB];
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = fields(rows[i]);
    if (std::stod(f[t]) < 5.0) {
      ASSERT_EQ(f[dB], trim) << rows[i];
    } else {
      ASSERT_NEAR(std::stod(f[dB]) - std::stod(trim), std::numbers::pi / 180.0, 1e-15) << rows[i];
    }
  }
}

}  // namespace
