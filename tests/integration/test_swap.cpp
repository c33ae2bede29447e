// Every service lives on its topics (issue 11, docs/topic-contract.md): a service of the run replaced by one started
// by hand from another scenario file, and the flight follows that service — every vehicle's history equals, bit for
// bit, the in-process run of the scenario the replacement was started with.
#include <gtest/gtest.h>

#include "harness.hpp"
#include "landsim/dds/participant.hpp"

using namespace harness;

namespace {

// A copy of a deploy/ scenario in dir with the aircraft path made absolute and `edits` (from, to) applied.
std::string edited_copy(const std::string& name, const std::string& dir, const std::string& as,
                        const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = read_file(scenario(name));
  text.replace(text.find("aircraft: ../aircraft/"), 22, "aircraft: " + std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft/");
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error(name + " has no '" + from + "'");
    text.replace(at, from.size(), to);
  }
  const std::string path = dir + "/" + as;
  std::ofstream(path) << text;
  return path;
}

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
  const std::string file = edited_copy("ship_landing.yaml", dir, "ship_landing.yaml", {});
  // The same world but a ship that sails 25° to port of the original course and 2 m/s faster.
  const std::string moved = edited_copy("ship_landing.yaml", dir, "ship_moved.yaml",
                                        {{"course: 0 deg", "course: 25 deg"}, {"speed: 12 m/s", "speed: 14 m/s"}});
  expect_the_flight_follows_the_replacement(file, moved, "ship", 3, dir);
  const std::string summary = read_file(dir + "/distributed/summary.json");
  EXPECT_EQ(count(summary, "\"landed_on\": \"deck\""), 3u) << summary;
  EXPECT_EQ(count(summary, "\"within_tolerances\": true"), 3u) << summary;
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

}  // namespace
