#pragma once
// The Fast DDS profile of one host of a deployment (issue 15, docs/deployment.md "Profiles"): the project's profile
// (deploy/dds/landsim.xml, its QoS unchanged) with its participant made a client of the deployment's discovery
// servers, its UDP confined to the host's own address instead of 127.0.0.1 (shared memory stays, for the services
// of one host) and the deployment's lease. Every process of the host loads it (LANDSIM_DDS_PROFILE), and so does an
// external consumer that joins the run from a machine outside the deployment (with its own address).
#include <string>
#include <vector>

namespace landsim::dds {

struct DiscoveryServerAddress {
  std::string address;  // IPv4
  int port = 11811;     // UDP
  int id = 0;           // `fastdds discovery -i ID`: the GUID prefix the clients expect
};

struct HostNetwork {
  std::string address;                          // this host's IPv4 address
  std::vector<DiscoveryServerAddress> servers;  // the primary first, then the backup
  double lease = 10.0;                          // s
};

// The GUID prefix of `fastdds discovery -i id` (Fast DDS's well-known server prefix, the id in its third byte).
std::string discovery_server_prefix(int id);

// base: the text of the project's profile. Throws std::runtime_error when base lacks the parts it replaces (the
// participant profile "landsim", the loopback UDP transport).
std::string host_profile(const std::string& base, const HostNetwork& host);

}  // namespace landsim::dds
