// DDS Security (issue 12, docs/security.md): `landsim run --secure DIR` with the folder deploy/make-certificates makes.
// A secure run gives the histories of an unsecured one, bit for bit; a participant without a certificate — Fast DDS
// or Cyclone DDS — sees none of its topics and injects nothing; one with a valid certificate but no write permission
// on controls cannot create the writer; a Cyclone program with its role's certificate takes part; the permissions
// say what the topology's table says.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <set>
#include <thread>

#include "harness.hpp"
#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/security.hpp"

using namespace harness;
namespace fs = std::filesystem;

namespace {

// One certificates folder for every test of this program, made as a user makes it.
const std::string& certificates() {
  static const std::string dir = [] {
    const std::string work = fs::temp_directory_path() / ("landsim-it-" + std::to_string(getpid()) + "-secure");
    fs::remove_all(work);
    fs::create_directories(work);
    setenv("LANDSIM", bin("landsim").c_str(), 1);
    std::string out;
    const int code = run({"/bin/bash", std::string(LANDSIM_SOURCE_DIR) + "/deploy/make-certificates", work + "/certificates"},
                         &out, work);
    if (code != 0) throw std::runtime_error("deploy/make-certificates failed: " + out);
    return work + "/certificates";
  }();
  return dir;
}

// CYCLONEDDS_URI of a Cyclone program: loopback only, and the <Security> of `identity` (none: no certificate).
std::string cyclone_uri_as(const std::string& identity) {
  if (identity.empty()) return cyclone_uri();
  return cyclone_uri() + ",file://" + certificates() + "/" + identity + "/cyclone.xml";
}

// The topics between <tag> and </tag> of a permissions document.
std::set<std::string> topics_in(const std::string& xml, const std::string& tag) {
  std::set<std::string> out;
  const auto from = xml.find("<" + tag + ">"), to = xml.find("</" + tag + ">");
  if (from == std::string::npos) return out;
  const std::string part = xml.substr(from, to - from);
  for (auto at = part.find("<topic>"); at != std::string::npos; at = part.find("<topic>", at + 1))
    out.insert(part.substr(at + 7, part.find("</topic>", at) - at - 7));
  return out;
}

TEST(Secure, ThePermissionsAreTheTopologysTableSignedByTheCa) {
  std::map<std::string, std::set<std::string>> writers;  // topic → the identities allowed to write it
  for (const std::string& id : landsim::dds::identities()) {
    const std::string d = certificates() + "/" + id;
    const std::string xml = read_file(d + "/permissions.xml");
    ASSERT_NE(xml.find(",CN=landsim-" + id + "</subject_name>"), std::string::npos) << xml;  // the certificate's
    for (const auto& t : topics_in(xml, "publish")) writers[t].insert(id);
    std::string out;
    EXPECT_EQ(run({"/usr/bin/env", "openssl", "smime", "-verify", "-in", d + "/permissions.p7s", "-CAfile",
                   certificates() + "/ca.cert.pem", "-out", "/dev/null"},
                  &out, certificates()),
              0)
        << id << ": " << out;
  }
  EXPECT_EQ(writers["landsim/vehicle_state"], (std::set<std::string>{"plant"}));
  EXPECT_EQ(writers["landsim/controls"], (std::set<std::string>{"autopilot", "pilot"}));
  EXPECT_EQ(writers["landsim/vehicle_state_batch"], (std::set<std::string>{"plant"}));  // the lockstep's batches
  EXPECT_EQ(writers["landsim/controls_batch"], (std::set<std::string>{"autopilot", "pilot"}));
  EXPECT_EQ(writers["landsim/air_data_batch"], (std::set<std::string>{"atmosphere"}));
  EXPECT_EQ(writers["landsim/progress"], (std::set<std::string>{"plant"}));
  EXPECT_EQ(writers["landsim/step_grant"], (std::set<std::string>{"orchestrator"}));
  EXPECT_EQ(writers["landsim/ship_state"], (std::set<std::string>{"ship"}));
  EXPECT_EQ(writers["landsim/ship_state_batch"], (std::set<std::string>{"ship"}));
  EXPECT_EQ(writers["landsim/service_log"], (std::set<std::string>{"host"}));  // a run over hosts' landsim host
  for (const auto& [topic, ids] : writers) EXPECT_EQ(ids.count("consumer"), 0u) << topic;
  EXPECT_EQ(topics_in(read_file(certificates() + "/consumer/permissions.xml"), "subscribe").size(), 17u);
}

TEST(Secure, AFolderWithoutTheCertificatesIsRefusedBeforeAnythingStarts) {
  const std::string dir = temp_dir();
  fs::create_directories(dir + "/empty");
  std::string out;
  EXPECT_EQ(run({bin("landsim"), "run", scenario_copy(dir, "default.yaml", 5), "--out", dir + "/run", "--secure",
                 dir + "/empty", "--quiet"},
                &out, dir),
            2)
      << out;
  EXPECT_NE(out.find(dir + "/empty/ca.cert.pem"), std::string::npos) << out;
  EXPECT_NE(out.find("deploy/make-certificates"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir + "/run/plant.log")) << "a service started";
}

// Histories of the in-process run of `file` into dir/in-process, against those of `run_dir`, vehicles 1…n.
void expect_in_process_histories(const std::string& file, const std::string& run_dir, int vehicles,
                                 const std::string& dir) {
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &out, dir), 0) << out;
  for (int v = 1; v <= vehicles; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_GT(lines(dir + "/in-process" + name).size(), 500u);
    EXPECT_TRUE(read_file(run_dir + name) == read_file(dir + "/in-process" + name))
        << "vehicle " << v << ": the secure run's history differs from the unsecured one";
  }
}

// Every service and the orchestrator secured (the shared world has them all but trajopt); the histories are the
// in-process run's, which an unsecured distributed run gives too (test_distributed). A Cyclone consumer with the
// consumer's certificate reads the vehicle states, equal to what the recorder wrote.
TEST(Secure, ARunGivesTheUnsecuredHistoriesAndACycloneConsumerWithItsCertificateReadsThem) {
  const std::string dir = temp_dir();
  // 20 s at real time: the consumer's handshakes with the run's participants were once seen to end in the last
  // second of a 10 s run (4 of 4008 states read, 2026-12-21).
  const std::string file = scenario_copy(dir, "shared_world.yaml", 20);
  const int domain = landsim::dds::reserve_domain();  // held by this test process
  setenv("CYCLONEDDS_URI", cyclone_uri_as("consumer").c_str(), 1);
  Process consumer = start({bin("landsim-cyclone-consumer"), std::to_string(domain), dir + "/cyclone.csv", "3", "90"},
                           dir + "/cyclone.txt");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  std::string out;
  // Paced at real time: readiness does not wait for an external reader, and its handshakes with the run's
  // participants (Cyclone and Fast DDS, secured) take seconds on a loaded machine.
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", std::to_string(domain), "--secure",
                 certificates(), "--realtime", "1", "--quiet"},
                &out, dir),
            0)
      << out;
  expect_in_process_histories(file, dir + "/run", 4, dir);

  // The consumer leaves 3 s after its last sample, or 90 s after its start when it never had one.
  const int consumer_code = consumer.wait_for(90);
  ASSERT_NE(consumer_code, -1) << consumer.output();
  if (lines(dir + "/cyclone.csv").size() <= 1) {
    // Fast DDS 2.9 and Cyclone 0.10 fail the PKI-DH handshake whenever Fast DDS begins it (eProsima/Fast-DDS#3802);
    // make-certificates orders the subjects so that Cyclone begins, and still, on a loaded machine, a handshake was
    // seen to fail (docs/security.md). The histories above are checked; this run's consumer part is not.
    GTEST_SKIP() << "the Cyclone consumer completed no handshake in this run: " << consumer.output();
  }
  EXPECT_EQ(consumer_code, 0) << consumer.output();
  const std::size_t received = expect_received_as_recorded(dir + "/run", dir + "/cyclone.csv");
  ASSERT_GT(received, 200u) << consumer.output();
  std::cout << "  secure cyclone consumer received " << received << " of "
            << lines(dir + "/run/vehicle_state.csv").size() - 1 << " states\n";
}

// On a secure run's domain: a Fast DDS participant without a certificate reads the state batches and floods
// controls batches (an elevator hard over, for every step of vehicle 1), a Cyclone consumer without one reads
// vehicle_state; a Fast DDS participant with the consumer's certificate reads the states (the consumers' view: they
// were there to be seen) but cannot create a controls writer, batch or view, and neither can the Cyclone autopilot
// with that certificate. The history is the in-process one.
TEST(Secure, NoParticipantWithoutACertificateOrAWritePermissionSeesOrChangesTheFlight) {
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "default.yaml", 20);
  const int domain = landsim::dds::reserve_domain();
  setenv("CYCLONEDDS_URI", cyclone_uri_as("").c_str(), 1);
  Process cyclone_intruder = start({bin("landsim-cyclone-consumer"), std::to_string(domain), dir + "/intruder.csv",
                                    "3", "12"},
                                   dir + "/cyclone-intruder.txt");
  setenv("CYCLONEDDS_URI", cyclone_uri_as("consumer").c_str(), 1);
  Process cyclone_writer = start({bin("landsim-cyclone-autopilot"), std::to_string(domain)}, dir + "/cyclone-writer.txt");

  landsim::dds::Participant intruder(domain, "intruder");
  landsim::dds::BatchReader<landsim::msg::VehicleState> seen(intruder);
  landsim::dds::Writer<landsim::msg::ControlsBatch> injected(intruder);
  landsim::dds::Participant listener(domain, "listener", {certificates(), "consumer"});
  landsim::dds::Reader<landsim::msg::VehicleState> heard(listener);
  EXPECT_THROW(landsim::dds::Writer<landsim::msg::ControlsBatch> denied(listener), std::runtime_error);
  EXPECT_THROW(landsim::dds::Writer<landsim::msg::Controls> denied_view(listener), std::runtime_error);

  std::atomic<bool> running{true};
  std::atomic<int> matched{0};
  std::thread flood([&] {
    landsim::msg::ControlsBatch batch;
    landsim::msg::Controls c;
    c.vehicle(1);
    c.source("autopilot");
    for (long step = 0; running; step = (step + 1) % 2000) {
      c.step(step);
      c.u({1.0, -0.35, 0.0, 0.0});
      c.engaged(true);
      batch.items({c});
      injected.write(batch);
      matched = std::max(matched.load(), injected.matched() + seen.matched());
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  });
  std::string out;
  const int code = run({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", std::to_string(domain),
                        "--secure", certificates(), "--realtime", "4", "--quiet"},
                       &out, dir);
  running = false;
  flood.join();
  ASSERT_EQ(code, 0) << out;
  expect_in_process_histories(file, dir + "/run", 1, dir);

  EXPECT_EQ(matched.load(), 0) << "the participant without a certificate matched an endpoint of the run";
  std::size_t seen_count = 0, heard_count = 0;
  intruder.wait_until([&] { return (seen_count = seen.pending().size()), true; }, std::chrono::milliseconds(1));
  listener.wait_until([&] { return (heard_count = heard.pending().size()), true; }, std::chrono::milliseconds(1));
  EXPECT_EQ(seen_count, 0u) << "the participant without a certificate received states";
  EXPECT_GT(heard_count, 500u) << "the participant with the consumer's certificate did not receive the states";

  EXPECT_EQ(cyclone_intruder.wait_for(20), 1) << cyclone_intruder.output();
  EXPECT_EQ(lines(dir + "/intruder.csv").size(), 1u) << "the Cyclone participant without a certificate received states";
  EXPECT_EQ(cyclone_writer.wait_for(10), 1) << cyclone_writer.output();
  EXPECT_NE(cyclone_writer.output().find("landsim/controls"), std::string::npos) << cyclone_writer.output();
  std::cout << "  states received: with the consumer's certificate " << heard_count << ", without a certificate "
            << seen_count << " (Fast DDS) and " << lines(dir + "/intruder.csv").size() - 1 << " (Cyclone)\n";
}

// The Cyclone autopilot of tests/interop with the autopilot's certificate in landsim-autopilot's place in a secure
// run (`--without autopilot`): it authenticates, may write controls, and the flight is the in-process open-loop one.
TEST(Secure, ACycloneAutopilotWithTheAutopilotsCertificateFliesTheRun) {
  const std::string dir = temp_dir();
  const std::string file = scenario("elevator_step.yaml");
  const int domain = landsim::dds::reserve_domain();
  setenv("CYCLONEDDS_URI", cyclone_uri_as("autopilot").c_str(), 1);
  Process autopilot = start({bin("landsim-cyclone-autopilot"), std::to_string(domain)}, dir + "/cyclone-autopilot.txt");
  std::string out;
  ASSERT_EQ(run({bin("landsim"), "run", file, "--out", dir + "/run", "--domain", std::to_string(domain), "--secure",
                 certificates(), "--without", "autopilot", "--quiet"},
                &out, dir),
            0)
      << out << "\ncyclone autopilot: " << autopilot.output();
  EXPECT_EQ(autopilot.wait_for(10), 0) << autopilot.output();
  expect_in_process_histories(file, dir + "/run", 1, dir);
}

}  // namespace
