// An external consumer that no one here wrote — Eclipse Cyclone DDS, types from our idl/ by Cyclone's idlc —
// reads the vehicle states of a distributed run, equal to what the recorder wrote; and, while it runs, a
// capture on every interface finds no UDP packet outside loopback (docs/architecture.md "Discovery").
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "harness.hpp"
#include "landsim/dds/participant.hpp"

using namespace harness;

namespace {

std::string short_default(const std::string& dir, double seconds) { return scenario_copy(dir, "default.yaml", seconds); }

// A domain for this test alone: reserved by the same lock as every run's (held while the test process lives), so no
// parallel run or test can take it (an unlocked pick once ran into another run's stop grant).
int test_domain() { return landsim::dds::reserve_domain(); }

TEST(Interop, ACycloneDdsConsumerReadsWhatTheRecorderWrote) {
  const std::string dir = temp_dir();
  const std::string file = short_default(dir, 10);
  const int domain = test_domain();
  setenv("CYCLONEDDS_URI", cyclone_uri().c_str(), 1);
  Process consumer = start({bin("landsim-cyclone-consumer"), std::to_string(domain), dir + "/cyclone.csv", "3", "60"},
                           dir + "/cyclone.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::string out;
  // Paced (5x real time) so that discovery between the two implementations has happened well before the end.
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", std::to_string(domain), "--realtime",
                 "5", "--quiet"},
                &out, dir),
            0)
      << out;
  ASSERT_EQ(consumer.wait_for(20), 0) << consumer.output();

  const std::size_t received = expect_received_as_recorded(dir + "/run", dir + "/cyclone.csv");
  ASSERT_GT(received, 200u) << consumer.output();
  std::cout << "  cyclone consumer received " << received << " of " << lines(dir + "/run/vehicle_state.csv").size() - 1
            << " states\n";
}

// `landsim run --ros2` (docs/topic-contract.md "ROS 2 names"): every process of the run on ROS 2's names, and the
// Cyclone consumer reads rt/landsim/vehicle_state, of type landsim::msg::dds_::VehicleState_ without a key, as a
// ROS 2 subscription to /landsim/vehicle_state would: the recorder's values.
TEST(Interop, ACycloneConsumerReadsARos2NamedRun) {
  const std::string dir = temp_dir();
  const std::string file = short_default(dir, 10);
  const int domain = test_domain();
  setenv("CYCLONEDDS_URI", cyclone_uri().c_str(), 1);
  Process consumer = start({bin("landsim-cyclone-consumer"), std::to_string(domain), dir + "/cyclone.csv", "3", "60", "ros2"},
                           dir + "/cyclone.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", std::to_string(domain), "--realtime",
                 "5", "--ros2", "--quiet"},
                &out, dir),
            0)
      << out;
  ASSERT_EQ(consumer.wait_for(20), 0) << consumer.output();
  const std::size_t received = expect_received_as_recorded(dir + "/run", dir + "/cyclone.csv");
  ASSERT_GT(received, 200u) << consumer.output();
  EXPECT_NE(read_file(dir + "/run/manifest.txt").find("dds naming ros2"), std::string::npos);
  std::cout << "  ros2-named: cyclone consumer received " << received << " of "
            << lines(dir + "/run/vehicle_state.csv").size() - 1 << " states\n";
}

// Types at run time (docs/topic-contract.md): on a `landsim run --type-information`, a Fast DDS program with none of
// our types compiled in learns each topic's type from discovery's TypeInformation and the run's TypeLookup servers,
// and decodes the samples with the IDL's member names — the vehicle states equal to the recorder's rows. The
// batches carry no type information (Fast DDS 2.9 crashes building a sequence of structs); the consumer says so.
// And why it is not the default: a Cyclone DDS consumer beside it rejects every endpoint's discovery data (Fast DDS
// 2.9's TYPE_INFORMATION parameter is invalid to it) and receives nothing — the tests above, on default runs, read.
TEST(Interop, ADynamicTypeConsumerDecodesTheTopicsItDidNotCompile) {
  const std::string dir = temp_dir();
  const std::string file = short_default(dir, 10);
  const int domain = test_domain();
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", (std::string(LANDSIM_SOURCE_DIR) + "/deploy/dds/landsim.xml").c_str(), 1);
  // Every topic of this run but the batches (default.yaml flies trimmed, with no control source: no controls).
  const std::vector<std::string> described = {"landsim/vehicle_state", "landsim/air_data",    "landsim/event",
                                              "landsim/run_config",    "landsim/vehicle_end", "landsim/summary",
                                              "landsim/step_grant"};
  std::string topics = "landsim/vehicle_state_batch";
  for (const auto& t : described) topics += "," + t;
  Process consumer = start({bin("landsim-dynamic-consumer"), std::to_string(domain), dir + "/dynamic.jsonl", topics, "3", "60"},
                           dir + "/dynamic.txt");
  setenv("CYCLONEDDS_URI", cyclone_uri().c_str(), 1);
  Process cyclone = start({bin("landsim-cyclone-consumer"), std::to_string(domain), dir + "/cyclone.csv", "3", "12"},
                          dir + "/cyclone.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", std::to_string(domain), "--realtime",
                 "5", "--type-information", "--quiet"},
                &out, dir),
            0)
      << out;
  ASSERT_EQ(consumer.wait_for(20), 0) << consumer.output();
  cyclone.wait_for(20);
  EXPECT_EQ(lines(dir + "/cyclone.csv").size(), 1u) << "Cyclone DDS read a run with type information: it could be "
                                                     << "the default (docs/topic-contract.md)";
  EXPECT_NE(read_file(dir + "/run/manifest.txt").find("dds type information"), std::string::npos);
  const std::string log = consumer.output();
  EXPECT_NE(log.find("landsim/vehicle_state_batch: no type information"), std::string::npos) << log;

  // The states as the Cyclone consumer writes them (%.17g), to compare with the recorder's rows.
  const auto number_text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  std::ofstream csv(dir + "/dynamic.csv");
  csv << "vehicle,step,t,x\n";
  std::map<std::string, int> per_topic;
  std::vector<std::string> state_members;
  for (const auto& line : lines(dir + "/dynamic.jsonl")) {
    const nlohmann::json j = nlohmann::json::parse(line);
    const std::string topic = j.at("topic");
    ++per_topic[topic];
    if (topic != "landsim/vehicle_state") continue;
    const auto& sample = j.at("sample");
    if (state_members.empty())
      for (const auto& [member, value] : sample.items()) state_members.push_back(member);
    csv << sample.at("vehicle").get<unsigned>() << "," << sample.at("step").get<long long>() << ","
        << number_text(sample.at("t").get<double>());
    for (const auto& x : sample.at("x")) csv << "," << number_text(x.get<double>());
    csv << "\n";
  }
  csv.close();
  // Every described topic's type resolved; the streams decoded. A one-shot topic (run_config at the start, the
  // ends and summaries at the end) may pass before the consumer has its type and a reader (best effort, volatile).
  for (const auto& t : described) {
    EXPECT_NE(log.find(t + ": type information, resolved as"), std::string::npos) << t << "\n" << log;
    if (t == "landsim/vehicle_state" || t == "landsim/air_data" || t == "landsim/step_grant" || t == "landsim/event")
      EXPECT_GT(per_topic[t], 0) << t << " was not decoded\n" << log;
  }
  // nlohmann's object keeps its keys sorted: the IDL's members, whatever the order.
  EXPECT_EQ(state_members, (std::vector<std::string>{"climb_rate", "engaged", "gear_height", "step", "t", "touchdown",
                                                     "u", "vehicle", "x"}));
  const std::size_t received = expect_received_as_recorded(dir + "/run", dir + "/dynamic.csv");
  EXPECT_GT(received, 200u) << log;
  std::cout << "  dynamic-type consumer: " << received << " of " << lines(dir + "/run/vehicle_state.csv").size() - 1
            << " states, " << per_topic.size() << " topics decoded\n";
}

TEST(Loopback, NoUdpPacketLeavesLoopbackDuringARun) {
  if (geteuid() != 0 || system("command -v tcpdump > /dev/null") != 0)
    GTEST_SKIP() << "needs root and tcpdump (deploy/install-deps installs it; CI runs as root)";
  const std::string dir = temp_dir();
  const std::string file = short_default(dir, 10);
  const int domain = test_domain();
  setenv("CYCLONEDDS_URI", cyclone_uri().c_str(), 1);
  // Two captures on every interface: what leaves loopback (must stay empty) and what stays (must not:
  // it shows the capture sees the run's own discovery traffic).
  Process outside = start({"/usr/bin/env", "tcpdump", "-i", "any", "-nn", "-U", "-w", dir + "/outside.pcap",
                           "udp and not (src net 127.0.0.0/8 and dst net 127.0.0.0/8)"},
                          dir + "/tcpdump-outside.txt");
  Process inside = start({"/usr/bin/env", "tcpdump", "-i", "any", "-nn", "-U", "-w", dir + "/inside.pcap",
                          "udp and src net 127.0.0.0/8 and dst net 127.0.0.0/8"},
                         dir + "/tcpdump-inside.txt");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  Process consumer = start({bin("landsim-cyclone-consumer"), std::to_string(domain), dir + "/cyclone.csv", "2", "30"},
                           dir + "/cyclone.txt");
  // The Fast DDS dynamic-type consumer too: it once took the vendor's default QoS and announced itself by multicast
  // on eth0 (its profile is now loaded by name).
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", (std::string(LANDSIM_SOURCE_DIR) + "/deploy/dds/landsim.xml").c_str(), 1);
  Process dynamic = start({bin("landsim-dynamic-consumer"), std::to_string(domain), dir + "/dynamic.jsonl",
                           "landsim/vehicle_state", "2", "8"},
                          dir + "/dynamic.txt");
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", std::to_string(domain), "--realtime",
                 "5", "--quiet"},
                &out, dir),
            0)
      << out;
  consumer.wait_for(20);
  dynamic.wait_for(15);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(outside.pid, SIGINT);
  kill(inside.pid, SIGINT);
  outside.wait_for(5);
  inside.wait_for(5);
  const auto count = [&](const std::string& pcap) {
    std::string text;
    run({"/usr/bin/env", "tcpdump", "-nn", "-r", pcap}, &text, dir);
    int n = 0;
    for (const auto& l : lines(dir + "/command-output.txt"))
      if (l.find(" IP ") != std::string::npos || l.find(" IP6 ") != std::string::npos) ++n;
    return std::make_pair(n, text);
  };
  const auto [leaving, leaving_text] = count(dir + "/outside.pcap");
  const auto [staying, staying_text] = count(dir + "/inside.pcap");
  EXPECT_EQ(leaving, 0) << "UDP packets outside loopback:\n" << leaving_text;
  EXPECT_GT(staying, 0) << "the capture saw no loopback traffic either: it proves nothing\n" << staying_text;
  std::cout << "  UDP packets on loopback " << staying << ", elsewhere " << leaving << "\n";
}

}  // namespace
