// A deployment over test hosts (issue 15, docs/deployment.md): hosts are network namespaces on a bridge of their own
// (tests/integration/test-network), each host's processes load the profile `landsim host --profile` makes from the
// deployment file, and find each other through the deployment's discovery servers, which `landsim host` starts.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <optional>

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
  explicit TestNetwork(const std::string& folder, int hosts = 3) : dir(folder) {
    std::string out;
    up = run({kNetwork, "up", name, std::to_string(hosts), "--owner", std::to_string(getpid())}, &out, dir) == 0;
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

// Whether process `pid` lives in the network namespace at `ns` (/run/netns/NAME, /proc/self/ns/net): tests beside
// this one use the same addresses in namespaces of their own, so a process is looked for in this test's.
bool in_namespace(pid_t pid, const std::string& ns) {
  struct stat a {}, b {};
  return stat(("/proc/" + std::to_string(pid) + "/ns/net").c_str(), &a) == 0 && stat(ns.c_str(), &b) == 0 &&
         a.st_ino == b.st_ino && a.st_dev == b.st_dev;
}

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

// Why test hosts cannot be made here, if they cannot (empty: they can).
std::string no_test_hosts() {
  if (geteuid() != 0) return "needs root for network namespaces";
  if (system("/usr/sbin/ip netns add landsim-probe-$$ 2> /dev/null && /usr/sbin/ip netns del landsim-probe-$$") != 0)
    return "the kernel refused a network namespace (ip netns add)";
  if (system("command -v fastdds > /dev/null") != 0) return "needs fastdds (fastdds-tools, deploy/install-deps)";
  return "";
}

TEST(Deployment, HostsMeetThroughTheDiscoveryServersAndTheBackupServesWhenThePrimaryIsGone) {
  if (const std::string why = no_test_hosts(); !why.empty()) GTEST_SKIP() << why;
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
  EXPECT_EQ(find_process({"fast-discovery-server", "-i 0", "-l 10.237.0.2"},
                         [&](pid_t p) { return in_namespace(p, "/run/netns/" + net.name + "-2"); }),
            -1)
      << "the primary discovery server outlived its host";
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

// `landsim host … --scenario file --out out` on plant_host and world_host: what an ssh line would start there.
std::vector<Process> start_other_hosts(const TestNetwork& net, const std::string& file, const std::string& out,
                                       const std::string& deployment = kDeployment) {
  std::vector<Process> hosts;
  int i = 1;
  for (const char* host : {"plant_host", "world_host"}) {
    hosts.push_back(start(net.on(i, "", {bin("landsim"), "host", deployment, "--host", host, "--scenario", file,
                                         "--out", out}),
                          net.dir + "/host-" + host + ".txt"));
    ++i;
  }
  return hosts;
}

// The processes still running on the test hosts (their command lines).
std::vector<std::string> left_running(const TestNetwork& net) {
  std::vector<std::string> out;
  for (int i = 1; i <= 3; ++i) {
    std::string pids;
    run({"/usr/sbin/ip", "netns", "pids", net.name + "-" + std::to_string(i)}, &pids, net.dir);
    std::istringstream in(pids);
    for (std::string pid; in >> pid;) {
      std::string cmd = read_file("/proc/" + pid + "/cmdline");
      for (auto& c : cmd)
        if (c == '\0') c = ' ';
      out.push_back("host " + std::to_string(i) + ": " + cmd);
    }
  }
  return out;
}

// Every vehicle's history of the run in `out` equals the in-process run of `file` (`seconds` long at 100 Hz), byte for
// byte.
void expect_in_process_histories(const std::string& dir, const std::string& file, const std::string& out,
                                 double seconds) {
  std::string text;
  ASSERT_EQ(run({bin("landsim"), "run", "--in-process", file, "--out", dir + "/in-process"}, &text, dir), 0) << text;
  for (int v = 1; v <= 4; ++v) {
    const std::string name = "/vehicle_" + std::to_string(v) + ".csv";
    EXPECT_GT(lines(dir + "/in-process" + name).size(), static_cast<size_t>(seconds * 100));
    EXPECT_TRUE(read_file(out + name) == read_file(dir + "/in-process" + name))
        << "vehicle " << v << ": the run over hosts differs from the in-process one";
  }
}

TEST(Deployment, ThreeHostsFlyTheSharedWorldBitForBitAsInProcess) {
  // three_hosts.yaml: the plants on plant_host, the atmosphere and the ship on world_host (with the primary discovery
  // server), the autopilot, the recorder and the orchestrator on crew_host (with the backup).
  if (const std::string why = no_test_hosts(); !why.empty()) GTEST_SKIP() << why;
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "shared_world.yaml", 15);
  TestNetwork net(dir);
  ASSERT_TRUE(net.up);
  const std::string out = dir + "/three-hosts";
  std::vector<Process> hosts = start_other_hosts(net, file, out);
  std::string text;
  const auto begin = std::chrono::steady_clock::now();
  ASSERT_EQ(run(net.on(3, "", {bin("landsim"), "run", file, "--deployment", kDeployment, "--out", out, "--quiet"}),
                &text, dir),
            0)
      << text;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  // Each host's `landsim host` ends with its services, when the run has ended.
  for (Process& h : hosts) EXPECT_EQ(h.wait_for(20), 0) << h.output();
  expect_in_process_histories(dir, file, out, 15);
  // The other hosts' logs: each host's own, in its folder of the run folder (the test hosts share this file system),
  // and the copies their `landsim host` sent over DDS into the orchestrator's logs/ (as without a shared one).
  for (const char* log : {"plant_host/plant.log", "world_host/atmosphere.log", "world_host/ship.log",
                          "world_host/discovery-0.log"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/logs/" + log)) << log;
    EXPECT_TRUE(read_file(out + "/logs/" + log) == read_file(out + "/" + log)) << log;
  }
  EXPECT_NE(read_file(out + "/logs/world_host/discovery-0.log").find("Server is running"), std::string::npos);
  EXPECT_NE(read_file(out + "/manifest.txt").find("deployment " + kDeployment), std::string::npos);
  std::cout << "  15 s of the shared world over three hosts in " << wall << " s (start-up included)\n";
}

TEST(Deployment, VehiclesSplitOverTwoHostsFlyBitForBitAsInProcess) {
  // split_vehicles.yaml: the plant and the autopilot of vehicles 1 and 2 on plant_host, those of vehicles 3 and 4 on
  // crew_host beside the recorder and the orchestrator (which starts its host's share itself), the world on
  // world_host. Readiness waits for both shares (each vehicle's plant and autopilot).
  if (const std::string why = no_test_hosts(); !why.empty()) GTEST_SKIP() << why;
  const std::string split = std::string(LANDSIM_SOURCE_DIR) + "/deploy/deployments/split_vehicles.yaml";
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "shared_world.yaml", 10);
  TestNetwork net(dir);
  ASSERT_TRUE(net.up);
  const std::string out = dir + "/split";
  std::vector<Process> hosts = start_other_hosts(net, file, out, split);
  std::string text;
  ASSERT_EQ(run(net.on(3, "", {bin("landsim"), "run", file, "--deployment", split, "--out", out, "--quiet"}), &text,
                dir),
            0)
      << text;
  for (Process& h : hosts) EXPECT_EQ(h.wait_for(20), 0) << h.output();
  EXPECT_NE(hosts[0].output().find("--vehicles 1,2"), std::string::npos) << hosts[0].output();
  expect_in_process_histories(dir, file, out, 10);
  // Each share's log where it ran: vehicles 1–2's plant on plant_host, vehicles 3–4's in the orchestrator's folder.
  EXPECT_TRUE(std::filesystem::exists(out + "/plant_host/plant.log"));
  EXPECT_TRUE(std::filesystem::exists(out + "/plant.log"));
  EXPECT_NE(read_file(out + "/manifest.txt").find("started elsewhere plant atmosphere ship autopilot"), std::string::npos)
      << read_file(out + "/manifest.txt");
}

TEST(Deployment, AScenarioWhoseVehiclesTheSplitDoesNotMatchIsRefusedBeforeAnythingStarts) {
  // split_vehicles.yaml serves vehicles 1–4; elevator_step.yaml has one. Both commands refuse it (status 2), naming
  // the deployment file, before a discovery server or a service is started.
  const std::string split = std::string(LANDSIM_SOURCE_DIR) + "/deploy/deployments/split_vehicles.yaml";
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "elevator_step.yaml");
  for (const std::vector<std::string>& command :
       {std::vector<std::string>{bin("landsim"), "run", file, "--deployment", split, "--out", dir + "/run"},
        std::vector<std::string>{bin("landsim"), "host", split, "--host", "plant_host", "--scenario", file, "--out",
                                 dir + "/run"}}) {
    std::string text;
    EXPECT_EQ(run(command, &text, dir), 2) << text;
    EXPECT_NE(text.find(split + ": host plant_host's plant serves vehicle 2, which the scenario does not have"),
              std::string::npos)
        << text;
  }
  EXPECT_EQ(find_process({"fast-discovery-server", "-l 10.237.0.1"},
                         [](pid_t p) { return in_namespace(p, "/proc/self/ns/net"); }),
            -1);
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/plant_host"));
}

TEST(Deployment, DelayAndLossBetweenHostsChangeNoHistory) {
  // Every UDP datagram between the hosts held for 20 ms ± 5 ms (uniformly: they overtake each other) and 20 of every
  // 1000 dropped at random, on the bridge (test-network delay and loss: no netem here); the reliable topics resend
  // what is lost and put back in order what overtook. Each frame waits for several crossings of the delay, so the run
  // is short: 3 s of the shared world.
  if (const std::string why = no_test_hosts(); !why.empty()) GTEST_SKIP() << why;
  for (const char* tool : {"nft", "iptables-legacy"})
    if (system(("command -v " + std::string(tool) + " > /dev/null").c_str()) != 0)
      GTEST_SKIP() << "needs " << tool << " (deploy/install-deps)";
  const std::string dir = temp_dir();
  const double seconds = 3;
  const std::string file = scenario_copy(dir, "shared_world.yaml", seconds);
  TestNetwork net(dir);
  ASSERT_TRUE(net.up);
  std::string text;
  ASSERT_EQ(run({"/usr/bin/env", "LINK_DELAY=" + bin("landsim-link-delay"), kNetwork, "delay", net.name, "20", "5"},
                &text, dir),
            0)
      << text;
  // The delay is there: a round trip between two hosts takes two crossings. The ping goes before the run, through
  // world_host's discovery server alone: a discovery server ignores the domain (docs/deployment.md "Discovery"), so
  // a ping beside a run's services would meet them.
  const std::string plant = host_profile(dir, "plant_host"), crew = host_profile(dir, "crew_host");
  Process server = start(net.on(2, "", {bin("landsim"), "host", kDeployment, "--host", "world_host", "--logs", dir}),
                         dir + "/host-world-ping.txt");
  Process pong = start(net.on(1, plant, {bin("landsim-dds-ping"), "pong", "7"}), dir + "/pong.txt");
  std::smatch rtt;
  const std::string pinged = ping(net, crew, 50, "delayed");
  ASSERT_TRUE(std::regex_search(pinged, rtt, std::regex("p50 ([0-9.]+)"))) << pinged;
  EXPECT_GT(std::stod(rtt[1]), 30000) << "no delay between the hosts: " << pinged;
  kill(pong.pid, SIGTERM);
  pong.wait_for(5);
  kill(server.pid, SIGTERM);
  EXPECT_EQ(server.wait_for(10), 0) << server.output();

  const std::string out = dir + "/three-hosts";
  std::vector<Process> hosts = start_other_hosts(net, file, out);
  ASSERT_EQ(run({kNetwork, "loss", net.name, "20"}, &text, dir), 0) << text;
  ASSERT_EQ(run(net.on(3, "", {bin("landsim"), "run", file, "--deployment", kDeployment, "--out", out}), &text, dir), 0)
      << text;
  for (Process& h : hosts) EXPECT_EQ(h.wait_for(20), 0) << h.output();
  std::string dropped, delayed;
  run({kNetwork, "dropped", net.name}, &dropped, dir);
  EXPECT_GT(std::atol(dropped.c_str()), 0) << "the loss dropped nothing: it proves nothing";
  EXPECT_EQ(run({kNetwork, "delay", net.name, "0", "0"}, &delayed, dir), 0) << delayed;
  EXPECT_NE(delayed.find("delayed "), std::string::npos) << delayed;
  expect_in_process_histories(dir, file, out, seconds);
  // The run's own line at its end: "(distributed, …, 1.23 s wall, real-time factor 4.5x)".
  std::string factor;
  const std::regex figure("[0-9.]+ s wall, real-time factor [0-9.]+x");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), figure); it != std::sregex_iterator(); ++it)
    factor = it->str();
  std::cout << "  20 ms ± 5 ms and 2 % loss: a round trip p50 " << rtt[1] << " µs; "
            << std::atol(dropped.c_str()) << " datagrams dropped, " << delayed.substr(0, delayed.find('\n')) << "; "
            << factor << "\n";
}

// The orchestrator on crew_host with the run paced at 2× real time, and plant_host's link cut 4 s after it started.
Process start_paced_run_and_cut(const TestNetwork& net, const std::string& file, const std::string& out) {
  Process orchestrator = start(net.on(3, "", {bin("landsim"), "run", file, "--deployment", kDeployment, "--out", out,
                                              "--realtime", "2", "--quiet"}),
                               net.dir + "/orchestrator.txt");
  std::this_thread::sleep_for(std::chrono::seconds(4));
  std::string text;
  EXPECT_EQ(run({kNetwork, "cut", net.name, "1"}, &text, net.dir), 0) << text;
  return orchestrator;
}

TEST(Deployment, AConsumerOutsideTheFileSeesTheRunOnlyThroughTheDiscoveryServers) {
  // A fourth test host, not in three_hosts.yaml: a plain Fast DDS participant there (landsim-topic-probe) with the
  // profile `landsim host --profile --address` makes for it sees the run's topics; one with Fast DDS's defaults
  // (multicast discovery on its host's interfaces) sees none of them.
  if (const std::string why = no_test_hosts(); !why.empty()) GTEST_SKIP() << why;
  const std::string dir = temp_dir();
  const std::string file = scenario_copy(dir, "shared_world.yaml", 12);
  TestNetwork net(dir, 4);
  ASSERT_TRUE(net.up);
  std::string profile;
  ASSERT_EQ(run({bin("landsim"), "host", kDeployment, "--profile", "--address", "10.237.0.4"}, &profile, dir), 0)
      << profile;
  std::ofstream(dir + "/outside.xml") << profile;
  const std::string out = dir + "/three-hosts";
  std::vector<Process> hosts = start_other_hosts(net, file, out);
  Process orchestrator = start(net.on(3, "", {bin("landsim"), "run", file, "--deployment", kDeployment, "--out", out,
                                              "--realtime", "1", "--quiet"}),
                               dir + "/orchestrator.txt");
  std::this_thread::sleep_for(std::chrono::seconds(3));
  Process pointed = start(net.on(4, dir + "/outside.xml", {bin("landsim-topic-probe"), "0", "4"}), dir + "/pointed.txt");
  Process not_pointed = start({"/usr/sbin/ip", "netns", "exec", net.name + "-4", bin("landsim-topic-probe"), "0", "4"},
                              dir + "/not-pointed.txt");
  EXPECT_EQ(pointed.wait_for(20), 0) << pointed.output();
  EXPECT_EQ(not_pointed.wait_for(20), 0) << not_pointed.output();
  EXPECT_NE(pointed.output().find("topic landsim/vehicle_state"), std::string::npos) << pointed.output();
  EXPECT_EQ(not_pointed.output().find("landsim/"), std::string::npos) << not_pointed.output();
  EXPECT_EQ(orchestrator.wait_for(60), 0) << orchestrator.output();
  for (Process& h : hosts) h.wait_for(20);
}

// A run of `seconds` of the shared world over the three hosts, paced at 2× real time, plant_host's link cut 4 s in.
struct CutRun {
  std::string dir, file, out;
  TestNetwork net;
  std::vector<Process> hosts;
  std::optional<Process> orchestrator;
  explicit CutRun(double seconds)
      : dir(temp_dir()), file(scenario_copy(dir, "shared_world.yaml", seconds)), out(dir + "/three-hosts"), net(dir) {
    if (!net.up) return;
    hosts = start_other_hosts(net, file, out);
    orchestrator.emplace(start_paced_run_and_cut(net, file, out));
  }
};

TEST(Deployment, AShortLinkCutAndThePrimaryServerKilledMidRunChangeNothing) {
  // The run paced at 2× real time (20 s flown in about 10 s), plant_host's link cut for 3 s from 4 s on (inside the
  // deployment's 10 s lease: the reliable topics resend what was lost), then the primary discovery server killed.
  if (const std::string why = no_test_hosts(); !why.empty()) GTEST_SKIP() << why;
  CutRun r(20);
  ASSERT_TRUE(r.net.up);
  std::string text;
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_EQ(run({kNetwork, "mend", r.net.name, "1"}, &text, r.dir), 0) << text;
  const pid_t primary = find_process({"fast-discovery-server", "-i 0", "-l 10.237.0.2"},
                                     [&](pid_t p) { return in_namespace(p, "/run/netns/" + r.net.name + "-2"); });
  ASSERT_GT(primary, 0) << "no primary discovery server running";
  kill(primary, SIGKILL);
  EXPECT_EQ(r.orchestrator->wait_for(60), 0) << r.orchestrator->output();
  for (Process& h : r.hosts) h.wait_for(20);
  EXPECT_NE(read_file(r.out + "/world_host/discovery-0.log").size(), 0u);
  expect_in_process_histories(r.dir, r.file, r.out, 20);
}

TEST(Deployment, ALinkCutLongerThanTheLeaseStopsTheRunNamingTheHostAndLeavesNothingRunning) {
  if (const std::string why = no_test_hosts(); !why.empty()) GTEST_SKIP() << why;
  CutRun r(30);
  ASSERT_TRUE(r.net.up);
  const auto cut = std::chrono::steady_clock::now();
  const int code = r.orchestrator->wait_for(60);
  const double after = std::chrono::duration<double>(std::chrono::steady_clock::now() - cut).count();
  EXPECT_NE(code, 0) << r.orchestrator->output();
  EXPECT_NE(code, -1) << "the run did not stop within 60 s of the cut";
  EXPECT_NE(r.orchestrator->output().find("plant_host (10.237.0.1)"), std::string::npos) << r.orchestrator->output();
  // The cut-off plant leaves once it has lost every discovery server; then its host's `landsim host` ends (1: its
  // plant did not end well), and so does the world's.
  EXPECT_EQ(r.hosts[0].wait_for(60), 1) << r.hosts[0].output();
  EXPECT_EQ(r.hosts[1].wait_for(30), 0) << r.hosts[1].output();
  // The world's logs came over DDS; the cut-off host's could not.
  EXPECT_TRUE(std::filesystem::exists(r.out + "/logs/world_host/atmosphere.log"));
  EXPECT_NE(r.orchestrator->output().find("the logs of plant_host did not all arrive"), std::string::npos)
      << r.orchestrator->output();
  const std::vector<std::string> left = left_running(r.net);
  EXPECT_TRUE(left.empty()) << "still running: " << left.front();
  std::cout << "  the run stopped " << after << " s after the cut (lease 10 s)\n";
}

}  // namespace
