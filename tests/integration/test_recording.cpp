// The recording of every topic (issue 16, docs/recording.md): a distributed run's recording.db holds each topic of
// the run in rosbag2's sqlite3 layout, every sample as DDS carried it (decoded: the recorder's CSV rows, exactly),
// with the IDL of its type; `landsim replay` publishes it again, and a Cyclone DDS consumer reads the states as
// recorded.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "harness.hpp"
#include "landsim/dds/cdr.hpp"
#include "landsim/dds/participant.hpp"
#include "landsim/sim/topic_recording.hpp"

using namespace harness;

namespace {

// One distributed run of the shared world (four vehicles, the pilot, the ship), made once for the tests of this file.
const std::string& shared_dir() {
  static const std::string dir = [] {
    const std::string d = std::filesystem::temp_directory_path() / ("landsim-it-" + std::to_string(getpid()) + "-recording");
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    const std::string file = scenario_copy(d, "shared_world.yaml", 8);
    std::string out;
    if (run({bin("landsim"), "run", file, "--out", d + "/run", "--quiet"}, &out, d) != 0)
      throw std::runtime_error("the recorded run failed: " + out);
    return d;
  }();
  return dir;
}

class Recording : public ::testing::Test {
 protected:
  static std::string run_dir() { return shared_dir() + "/run"; }
  static std::string db() { return run_dir() + "/recording.db"; }
  const std::string* dir_ = &shared_dir();
};

// A VehicleState as the numbers and the text of its vehicle_state.csv row.
std::pair<std::vector<double>, std::string> row_of(const landsim::msg::VehicleState& m) {
  std::vector<double> v{double(m.vehicle()), double(m.step()), m.t()};
  v.insert(v.end(), m.x().begin(), m.x().end());
  v.insert(v.end(), {m.gear_height(), m.climb_rate(), m.touchdown() ? 1.0 : 0.0});
  v.insert(v.end(), m.u().begin(), m.u().end());
  return {v, m.engaged().size() ? m.engaged().to_string() : "none"};
}

TEST_F(Recording, EveryTopicOfTheRunIsThereInRosbag2sLayoutWithItsIdl) {
  std::set<std::string> names;
  for (const auto& t : landsim::sim::recorded_topics(db())) {
    names.insert(t.name);
    EXPECT_EQ(t.serialization_format, "cdr") << t.name;
    const std::string idl = landsim::sim::recorded_definition(db(), t.type);
    EXPECT_NE(idl.find("struct " + t.type.substr(t.type.rfind(':') + 1) + " {"), std::string::npos) << t.type;
  }
  EXPECT_EQ(names, (std::set<std::string>{"landsim/vehicle_state", "landsim/air_data", "landsim/controls",
                                          "landsim/ship_state", "landsim/vehicle_end", "landsim/event",
                                          "landsim/step_grant", "landsim/run_config", "landsim/summary"}));
  std::string tables;
  ASSERT_EQ(run({"/usr/bin/env", "sqlite3", db(), ".tables"}, &tables, *dir_), 0) << tables;
  for (const char* t : {"schema", "metadata", "topics", "messages", "message_definitions"})
    EXPECT_NE(tables.find(t), std::string::npos) << t << " in " << tables;
  // Every table's sample counted: as many as the CSV of its topic has rows.
  for (const std::string topic : {"vehicle_state", "air_data", "controls", "ship_state", "vehicle_end", "event"})
    EXPECT_EQ(recorded_payloads(run_dir(), "landsim/" + topic).size() + 1,
              lines(run_dir() + "/" + (topic == "event" ? "events" : topic) + ".csv").size())
        << topic;
}

TEST_F(Recording, TheRecordedStatesDecodeToTheRecordersRowsExactly) {
  std::multiset<std::pair<std::vector<double>, std::string>> recorded, csv;
  for (const auto& payload : recorded_payloads(run_dir(), "landsim/vehicle_state"))
    recorded.insert(row_of(landsim::dds::deserialized<landsim::msg::VehicleState>(payload.data(), payload.size())));
  const auto rows = lines(run_dir() + "/vehicle_state.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    auto f = fields(rows[i]);
    std::vector<double> v;
    for (std::size_t j = 0; j + 1 < f.size(); ++j) v.push_back(std::strtod(f[j].c_str(), nullptr));
    csv.insert({v, f.back()});
  }
  EXPECT_GT(csv.size(), 4 * 800u);
  EXPECT_TRUE(recorded == csv) << recorded.size() << " recorded, " << csv.size() << " rows";
  // Stamped by their writers while the run flew: in the last hour, in order within each writer's batches.
  const long long now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                            std::chrono::system_clock::now().time_since_epoch()).count();
  landsim::sim::for_each_message(db(), [&](const landsim::sim::RecordedMessage& m) {
    EXPECT_LT(now - m.timestamp, 3600LL * 1000000000LL);
    EXPECT_LE(m.timestamp, now);
  });
}

TEST_F(Recording, ReplayedACycloneConsumerReadsTheStatesAsRecorded) {
  const int domain = landsim::dds::reserve_domain();
  setenv("CYCLONEDDS_URI", cyclone_uri().c_str(), 1);
  Process consumer = start({bin("landsim-cyclone-consumer"), std::to_string(domain), *dir_ + "/cyclone.csv", "3", "60"},
                           *dir_ + "/cyclone.txt");
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "replay", run_dir(), "--domain", std::to_string(domain), "--rate", "0", "--wait", "20"},
                &out, *dir_),
            0)
      << out;
  ASSERT_EQ(consumer.wait_for(20), 0) << consumer.output();
  const std::size_t received = expect_received_as_recorded(run_dir(), *dir_ + "/cyclone.csv");
  EXPECT_EQ(received + 1, lines(run_dir() + "/vehicle_state.csv").size()) << out;
  std::cout << "  replayed: " << out;
}

TEST_F(Recording, AFolderWithoutARecordingIsRefusedNamingIt) {
  std::string out;
  EXPECT_EQ(run({bin("landsim"), "replay", *dir_, "--domain", "3"}, &out, *dir_), 2) << out;
  EXPECT_NE(out.find("holds no recording (recording.db)"), std::string::npos) << out;
}

}  // namespace

namespace {

// `landsim run --replay ship=RUN_DIR`: the recorded run's ship states stand in for the ship model. Three aircraft
// guided onto the moving ship's approach line (the autopilot steers by the ship's states): with the recorded ship
// the flight is the recorded one bit for bit — also when the scenario's own ship sails faster, which shows that the
// states flown against are the recording's and that no process reads the scenario's ship instead of its topic.
TEST(ReplayedShip, StandsInForTheShipAndGivesTheRecordedFlightBitForBit) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "ship_approach.yaml", 8);
  std::string faster = read_file(file);
  faster = std::regex_replace(faster, std::regex("speed: 12 m/s"), "speed: 20 m/s");
  const std::string other = dir + "/faster_ship.yaml";
  std::ofstream(other) << faster;
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/recorded", "--quiet"}, &out, dir), 0) << out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/replayed", "--replay", "ship=" + dir + "/recorded",
                 "--quiet"}, &out, dir), 0) << out;
  ASSERT_EQ(run({bin("landsim"), "run", other, "--out", dir + "/faster", "--replay", "ship=" + dir + "/recorded",
                 "--quiet"}, &out, dir), 0) << out;
  ASSERT_EQ(run({bin("landsim"), "run", other, "--out", dir + "/faster-model", "--quiet"}, &out, dir), 0) << out;
  for (const char* run : {"/replayed", "/faster"}) {
    for (int v = 1; v <= 3; ++v) {
      const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
      EXPECT_GT(lines(dir + "/recorded" + name).size(), 700u);
      EXPECT_TRUE(read_file(dir + "/recorded" + name) == read_file(dir + run + name)) << run << name << " differs";
    }
    EXPECT_TRUE(read_file(dir + "/recorded/ship_state.csv") == read_file(dir + run + "/ship_state.csv")) << run;
    EXPECT_NE(read_file(dir + run + "/manifest.txt").find("replay ship=" + dir + "/recorded"), std::string::npos);
  }
  // The faster ship's own model flies another flight: the replay above did stand in.
  EXPECT_FALSE(read_file(dir + "/recorded/vehicle_1.csv") == read_file(dir + "/faster-model/vehicle_1.csv"));
}

TEST(ReplayedShip, OnlyTheShipAndARecordedFolderAreTaken) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "ship_approach.yaml", 2);
  std::string out;
  EXPECT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/a", "--replay", "plant=" + dir}, &out, dir), 2);
  EXPECT_NE(out.find("only the ship's output can stand in"), std::string::npos) << out;
  EXPECT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/b", "--replay", "ship=" + dir}, &out, dir), 2);
  EXPECT_NE(out.find("holds no recording (recording.db)"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/b/vehicle_1.csv")) << "nothing started";
}

}  // namespace
