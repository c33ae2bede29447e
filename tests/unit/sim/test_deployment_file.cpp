// The deployment file (issue 15, docs/deployment.md): the shipped one reads, and every mistake is refused naming
// file, line and field.
#include <gtest/gtest.h>

#include "landsim/sim/deployment_file.hpp"
#include "landsim/sim/input_error.hpp"
#include "temp_files.hpp"

namespace {

using namespace landsim::sim;

const DeploymentServices kServices{{"plant", "atmosphere", "ship", "autopilot", "pilot", "trajopt", "recorder"},
                                   {"plant", "autopilot"}};
const std::string kShipped = "deploy/deployments/three_hosts.yaml";

TEST(DeploymentFile, TheShippedThreeHostsRead) {
  const Deployment d = load_deployment(std::string(LANDSIM_SOURCE_DIR) + "/" + kShipped, kServices);
  ASSERT_EQ(d.hosts.size(), 3u);
  EXPECT_EQ(d.hosts[0].name, "plant_host");
  EXPECT_EQ(d.hosts[1].address, "10.237.0.2");
  EXPECT_EQ(d.host_of("ship")->name, "world_host");
  EXPECT_EQ(d.host_of("recorder")->name, "crew_host");
  EXPECT_EQ(d.host_of("orchestrator"), nullptr);
  EXPECT_EQ(d.orchestrator, "crew_host");
  EXPECT_EQ(d.primary.address, "10.237.0.2");
  EXPECT_EQ(d.primary.port, 11811);
  EXPECT_EQ(d.primary.id, 0);
  ASSERT_TRUE(d.backup);
  EXPECT_EQ(d.backup->address, "10.237.0.3");
  EXPECT_EQ(d.backup->id, 1);
  EXPECT_EQ(d.transport, "udp");
  EXPECT_EQ(d.lease, 10.0);
  EXPECT_EQ(d.domain, 0);
}

// A shipped file (three_hosts.yaml unless given) with one edit: refused at `line`, naming `field`, saying `words`.
void expect_refused(const std::string& from, const std::string& to, int line, const std::string& field,
                    const std::string& words, const std::string& shipped = kShipped) {
  const std::string file = write_temp("deployment.yaml", edited(source_file(shipped), from, to));
  try {
    load_deployment(file, kServices);
    ADD_FAILURE() << "accepted: " << to;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(DeploymentFile, EveryMistakeNamesFileLineAndField) {
  expect_refused("address: 10.237.0.2", "address: 10.237.0.300", 11, "hosts[1].address", "not a host's IPv4");
  expect_refused("address: 10.237.0.2", "address: 10.237.0.1", 11, "hosts[1].address", "host 'plant_host''s already");
  expect_refused("services: [atmosphere, ship]", "services: [atmosphere, sheep]", 12, "hosts[1].services",
                 "'sheep' is not a service");
  expect_refused("services: [atmosphere, ship]", "services: [atmosphere, plant]", 12, "hosts[1].services",
                 "'plant' runs on host 'plant_host' already");
  expect_refused("- name: world_host", "- name: plant_host", 10, "hosts[1].name", "a second host named");
  expect_refused("- name: world_host", "- name: 2world", 10, "hosts[1].name", "not a name");
  expect_refused("orchestrator: crew_host", "orchestrator: bridge", 16, "orchestrator", "no host 'bridge'");
  expect_refused("primary: {host: world_host, port: 11811}", "primary: {host: world_host, port: 80}", 18,
                 "discovery.primary.port", "from 1024 to 65535");
  expect_refused("backup: {host: crew_host, port: 11812}", "backup: {host: world_host, port: 11811}", 19,
                 "discovery.backup.port", "elsewhere than the primary");
  expect_refused("backup: {host: crew_host, port: 11812}", "backup: {host: ship_host}", 19, "discovery.backup.host",
                 "no host 'ship_host'");
  expect_refused("transport: udp", "transport: tcp", 20, "transport", "not one of: udp");
  expect_refused("domain: 0", "domain: 233", 21, "domain", "0 to 232");
  expect_refused("lease: 10 s", "lease: 10 m", 22, "lease", "");
  expect_refused("lease: 10 s", "leash: 10 s", 22, "leash", "unknown");
}

TEST(DeploymentFile, AServiceSplitByVehicleReadsAndOverlapsAreRefused) {
  const std::string split = "deploy/deployments/split_vehicles.yaml";
  const Deployment d = load_deployment(std::string(LANDSIM_SOURCE_DIR) + "/" + split, kServices);
  ASSERT_EQ(d.hosts_of("plant").size(), 2u);
  EXPECT_EQ(d.host_of("plant", {2})->name, "plant_host");
  EXPECT_EQ(d.host_of("plant", {4})->name, "crew_host");
  EXPECT_EQ(d.host_of("plant", {5}), nullptr);
  EXPECT_EQ(d.host_of("ship", {4})->name, "world_host");  // a service not split serves every vehicle
  EXPECT_TRUE(d.hosts[2].serves("autopilot", 3));
  EXPECT_FALSE(d.hosts[2].serves("autopilot", 1));
  const auto refused = [&](const std::string& from, const std::string& to, int line, const std::string& field,
                           const std::string& words) { expect_refused(from, to, line, field, words, split); };
  refused("{plant: [3, 4], autopilot: [3, 4]}", "{plant: [2, 3], autopilot: [3, 4]}", 17, "hosts[2].vehicles",
          "vehicle 2's plant runs on host 'plant_host' already");
  refused("{plant: [3, 4], autopilot: [3, 4]}", "{autopilot: [3, 4]}", 16, "hosts[2].services",
          "'plant' runs on host 'plant_host' already (to split it by vehicle, give each host its vehicles)");
  refused("{plant: [1, 2], autopilot: [1, 2]}", "{plant: [1, 2], autopilot: [1, 2], ship: [1]}", 10,
          "hosts[0].vehicles.ship", "only plant, autopilot may be split");
  refused("{plant: [1, 2], autopilot: [1, 2]}", "{plant: [1, 2], pilot: [1, 2]}", 10, "hosts[0].vehicles.pilot",
          "only plant, autopilot may be split");
  refused("services: [plant, autopilot]\n    vehicles: {plant: [1, 2], autopilot: [1, 2]}",
          "services: [plant]\n    vehicles: {plant: [1, 2], autopilot: [1, 2]}", 10, "hosts[0].vehicles.autopilot",
          "not among this host's services");
  refused("{plant: [1, 2], autopilot: [1, 2]}", "{plant: [1, 1], autopilot: [1, 2]}", 10, "hosts[0].vehicles.plant",
          "vehicle 1 is named twice");
  refused("{plant: [1, 2], autopilot: [1, 2]}", "{plant: [0.5], autopilot: [1, 2]}", 10, "hosts[0].vehicles.plant",
          "whole numbers");
}

}  // namespace
