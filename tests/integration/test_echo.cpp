// Watching a run (issue 16, docs/topic-contract.md "Watching a run"): `landsim echo`, a live run's samples as JSON
// lines equal to the recorder's rows for the same steps, from a best-effort reader that cannot slow or stall the run
// (a consumer stopped for 10 s mid-run changes neither the run's history nor its end); `landsim topics`, the
// topics with their types, writers and readers; `landsim runs`, the runs alive on this host.
#include <gtest/gtest.h>

#include <cstdlib>

#include "harness.hpp"
#include "landsim/dds/participant.hpp"

namespace {

using namespace harness;

// The recorder's vehicle_state.csv rows of one vehicle, by step: column name → text.
std::map<long, std::map<std::string, std::string>> recorded_states(const std::string& file, unsigned vehicle) {
  const std::vector<std::string> rows = lines(file);
  std::vector<std::string> header;
  std::stringstream h(rows.at(0));
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  std::map<long, std::map<std::string, std::string>> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::map<std::string, std::string> row;
    std::stringstream r(rows[i]);
    std::size_t k = 0;
    for (std::string c; std::getline(r, c, ',') && k < header.size(); ++k) row[header[k]] = c;
    if (std::stoul(row["vehicle"]) == vehicle) out[std::stol(row["step"])] = row;
  }
  return out;
}

// The JSON line's value as the recorder writes it in its CSV: numbers exact (both give the double back), the
// touchdown flag 0/1, an empty source "none".
bool same(const nlohmann::json& value, const std::string& cell) {
  if (value.is_boolean()) return cell == (value.get<bool>() ? "1" : "0");
  if (value.is_string()) return cell == (value.get<std::string>().empty() ? "none" : value.get<std::string>());
  return value.get<double>() == std::strtod(cell.c_str(), nullptr);
}

TEST(Echo, PrintsTheRecordersRowsAndAConsumerStoppedForTenSecondsChangesNothing) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "shared_world.yaml", 20);
  const int domain = landsim::dds::reserve_domain();  // held by this test; the run is told to use it
  // 20 s flown at 1.5× real time: some 13 s, in which the stopped consumer stays stopped for 10.
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", std::to_string(domain),
                           "--realtime", "1.5", "--quiet"},
                          dir + "/landsim.txt");
  Process echo = start({bin("landsim"), "echo", "vehicle_state", "--domain", std::to_string(domain), "--vehicle", "1"},
                       dir + "/echo.jsonl");
  Process stalled = start({bin("landsim"), "echo", "vehicle_state", "--domain", std::to_string(domain)},
                          dir + "/stalled.jsonl");
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_EQ(kill(stalled.pid, SIGSTOP), 0);
  // Meanwhile, `landsim topics`: the run's topics with their types, writers and readers (the echoes among them).
  std::string listed;
  EXPECT_EQ(run({bin("landsim"), "topics", "--domain", std::to_string(domain), "--wait", "1.5"}, &listed, dir), 0);
  EXPECT_NE(listed.find("landsim/vehicle_state  [landsim::msg::VehicleState]\n  writer: plant pid "),
            std::string::npos)
      << listed;
  for (const char* reader : {"atmosphere", "autopilot", "pilot", "recorder", "orchestrator", "echo (no role)"})
    EXPECT_NE(listed.find("  reader: " + std::string(reader) + " pid "), std::string::npos) << reader << "\n" << listed;
  EXPECT_NE(listed.find("landsim/air_data  [landsim::msg::AirData]\n  writer: atmosphere pid "), std::string::npos);
  std::this_thread::sleep_for(std::chrono::seconds(8));
  kill(stalled.pid, SIGCONT);
  ASSERT_EQ(landsim.wait_for(60), 0) << landsim.output();
  kill(echo.pid, SIGTERM);
  kill(stalled.pid, SIGTERM);
  EXPECT_EQ(echo.wait_for(10), 0) << echo.output();
  EXPECT_EQ(stalled.wait_for(10), 0);

  // Every line is JSON, and equal to the recorder's row of the same step, column by column.
  const auto rows = recorded_states(dir + "/run/vehicle_state.csv", 1);
  std::size_t compared = 0;
  for (const std::string& line : lines(dir + "/echo.jsonl")) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ASSERT_EQ(j["vehicle"], 1);
    const auto row = rows.find(j["step"].get<long>());
    ASSERT_NE(row, rows.end()) << line;
    ASSERT_EQ(j.size(), row->second.size()) << line;
    for (const auto& [column, cell] : row->second) EXPECT_TRUE(same(j[column], cell)) << column << ": " << line;
    ++compared;
  }
  EXPECT_GT(compared, 1000u) << "of " << rows.size() << " states";
  EXPECT_GT(lines(dir + "/stalled.jsonl").size(), 100u);  // it did read, before and after its stop
  // The run is the run without any consumer: every vehicle's history equals the in-process one.
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &out, dir), 0) << out;
  for (int v = 1; v <= 4; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_TRUE(read_file(dir + "/run" + name) == read_file(dir + "/in-process" + name)) << name;
  }
  std::cout << "  " << compared << " lines of vehicle 1 equal to the recorder's rows, of " << rows.size() << "\n";
}

TEST(Runs, ListsTheRunsAliveOnThisHostAndNotOnesWhoseOrchestratorIsGone) {
  const std::string dir = temp_dir();
  setenv("LANDSIM_RUNS_DIR", (dir + "/registry").c_str(), 1);  // this test's own listing, for its children too
  const std::string file = scenario_copy(dir, "shared_world.yaml", 10);
  // A file left by an orchestrator killed by SIGKILL: its pid is that of a child that has ended.
  const pid_t gone = fork();
  if (gone == 0) _exit(0);
  waitpid(gone, nullptr, 0);
  std::filesystem::create_directories(dir + "/registry");
  std::ofstream(dir + "/registry/" + std::to_string(gone) + ".json")
      << R"({"pid": )" << gone << R"(, "domain": 7, "run": "killed", "scenario": "x", "out": "y", "started_utc": "",
             "t": 1, "end_time": 2})";
  Process landsim = start({bin("landsim"), "run", file, "--out", dir + "/run", "--realtime", "2", "--quiet"},
                          dir + "/landsim.txt");
  std::string listed;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (listed.find(dir + "/run") == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    run({bin("landsim"), "runs"}, &listed, dir);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_NE(listed.find(std::to_string(landsim.pid) + " "), std::string::npos) << listed;
  EXPECT_NE(listed.find(file + " -> " + dir + "/run"), std::string::npos) << listed;
  EXPECT_EQ(listed.find("killed"), std::string::npos) << listed;
  ASSERT_EQ(landsim.wait_for(60), 0) << landsim.output();
  run({bin("landsim"), "runs"}, &listed, dir);
  EXPECT_EQ(listed, "no landsim run alive on this host\n");
  EXPECT_FALSE(std::filesystem::exists(dir + "/registry/" + std::to_string(landsim.pid) + ".json"));
  unsetenv("LANDSIM_RUNS_DIR");
}

}  // namespace
