// A deployment over test hosts (issue 15, docs/deployment.md): hosts are network namespaces on a bridge of their own
// (tests/integration/test-network), each host's processes load the profile `landsim host --profile` makes from the
// deployment file, and find each other through the deployment's discovery servers, which `landsim host` starts.
#include <gtest/gtest.h>

#include "harness.hpp"
#include "landsim/sim/deployment_file.hpp"

namespace {

using namespace harness;

const std::string kDeployment = std::string(LANDSIM_SOURCE_DIR) + "/deploy/deployments/three_hosts.yaml";
const std::string kNetwork = std::string(LANDSIM_SOURCE_DIR) + "/tests/integration/test-network";

// The test network of three hosts (plant_host, world_host, crew_host of three_hosts.yaml at 10.237.0.1–3), taken
// down when the test ends however it ends (and by its watcher if the test is killed).
struct TestNetwork {
  std::string name = "ld" + std::to_string(getpid() % 1000000);
  std::string dir;
  bool up = false;
  explicit TestNetwork(const std::string& folder) : dir(folder) {
    std::string out;
    up = run({kNetwork, "up", name, "3", "--owner", std::to_string(getpid())}, &out, dir) == 0;
    EXPECT_TRUE(up) << out;
  }
  ~TestNetwork() {
    std::string out;
    EXPECT_EQ(run({kNetwork, "down", name}, &out, dir), 0) << out;
  }
  // argv inside host i (1–3), with the host's DDS profile when given (`landsim host` makes its own from the
  // project's).
  std::vector<std::string> on(int i, const std::string& profile, std::vector<std::string> argv) const {
    std::vector<std::string> all{"/usr/bin/env"};
    if (!profile.empty()) all.push_back("LANDSIM_DDS_PROFILE=" + profile);
    for (const char* w : {"/usr/sbin/ip", "netns", "exec"}) all.push_back(w);
    all.push_back(name + "-" + std::to_string(i));
    all.insert(all.end(), argv.begin(), argv.end());
    return all;
  }
};

std::string host_profile(const std::string& dir, const std::string& host) {
  std::string profile;
  EXPECT_EQ(run({bin("landsim"), "host", kDeployment, "--host", host, "--profile"}, &profile, dir), 0) << profile;
  const std::string file = dir + "/" + host + ".xml";
  std::ofstream(file) << profile;
  return file;
}

// A ping of `count` round trips from crew_host to the pong on plant_host: its output ("dds_round_trip_us p50 …").
std::string ping(const TestNetwork& net, const std::string& crew, int count, const std::string& tag) {
  Process p = start(net.on(3, crew, {bin("landsim-dds-ping"), "ping", "7", std::to_string(count)}),
                    net.dir + "/ping-" + tag + ".txt");
  const int code = p.wait_for(60);
  EXPECT_EQ(code, 0) << tag << ": " << p.output();
  return p.output();
}

TEST(Deployment, HostsMeetThroughTheDiscoveryServersAndTheBackupServesWhenThePrimaryIsGone) {
  if (geteuid() != 0 || system("/usr/sbin/ip netns add landsim-probe-ns 2> /dev/null && "
                               "/usr/sbin/ip netns del landsim-probe-ns") != 0)
    GTEST_SKIP() << "needs root and network namespaces (ip netns): the kernel refused them";
  if (system("command -v fastdds > /dev/null") != 0) GTEST_SKIP() << "needs fastdds (fastdds-tools, deploy/install-deps)";
  const std::string dir = temp_dir();
  // The root namespace must see none of the test hosts' traffic: a capture on every interface during the test.
  Process capture = start({"/usr/bin/env", "tcpdump", "-i", "any", "-nn", "-U", "-w", dir + "/root.pcap",
                           "net 10.237.0.0/16"},
                          dir + "/tcpdump.txt");
  TestNetwork net(dir);
  ASSERT_TRUE(net.up);
  const std::string plant = host_profile(dir, "plant_host"), crew = host_profile(dir, "crew_host");
  // The primary discovery server on world_host, the backup on crew_host, each by its host's `landsim host`.
  Process primary = start(net.on(2, "", {bin("landsim"), "host", kDeployment, "--host", "world_host", "--logs", dir}),
                          dir + "/host-world.txt");
  Process backup = start(net.on(3, "", {bin("landsim"), "host", kDeployment, "--host", "crew_host", "--logs", dir}),
                         dir + "/host-crew.txt");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  Process pong = start(net.on(1, plant, {bin("landsim-dds-ping"), "pong", "7"}), dir + "/pong.txt");
  const std::string first = ping(net, crew, 300, "both-servers");
  EXPECT_NE(first.find("dds_round_trip_us p50"), std::string::npos) << first;

  // The primary gone (its host's `landsim host` stopped, and its server with it): a ping that starts now finds the
  // pong through the backup alone.
  kill(primary.pid, SIGTERM);
  EXPECT_EQ(primary.wait_for(10), 0) << primary.output();
  EXPECT_EQ(find_process({"fastdds", "discovery", "-i 0"}), -1) << "the primary discovery server outlived its host";
  const std::string second = ping(net, crew, 300, "backup-only");
  EXPECT_NE(second.find("dds_round_trip_us p50"), std::string::npos) << second;
  std::cout << "  through both servers: " << first << "  through the backup: " << second;

  kill(pong.pid, SIGTERM);
  pong.wait_for(5);
  kill(backup.pid, SIGTERM);
  EXPECT_EQ(backup.wait_for(10), 0) << backup.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(capture.pid, SIGINT);
  capture.wait_for(5);
  std::string seen;
  run({"/usr/bin/env", "tcpdump", "-nn", "-r", dir + "/root.pcap"}, &seen, dir);
  EXPECT_EQ(count(seen, " IP "), 0u) << "the root namespace saw the test hosts' traffic:\n" << seen;
}

}  // namespace
