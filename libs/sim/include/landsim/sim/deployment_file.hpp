#pragma once
// A deployment file (deploy/deployments/*.yaml, docs/deployment.md; issue 15): the hosts of a run spread over
// machines — each by name and address, with the services it runs — the host of the orchestrator, the Fast DDS
// discovery servers (a primary and a backup, each on a host and port), the transport between hosts and the lease
// after which a participant not heard from is gone. Everything is checked when the file is read, so that a bad file
// is refused naming file, line and field before anything starts.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace landsim::sim {

struct DeploymentHost {
  std::string name;     // a word: the --host of `landsim host`
  std::string address;  // IPv4, dotted: its services' UDP locators and interface
  std::vector<std::string> services;  // the services it runs (role names of the topology)
  // The vehicles that a service serves here (its --vehicles), for a service split over hosts; absent: all of them.
  std::map<std::string, std::vector<unsigned>> vehicles;
  int line = 0;         // in the deployment file

  bool runs(const std::string& service) const;
  // Whether the service runs here for this vehicle.
  bool serves(const std::string& service, unsigned vehicle) const;
};

struct DiscoveryServer {
  std::string host;     // a host of the file
  std::string address;  // the host's
  int port = 11811;     // UDP
  int id = 0;           // the server's id for `fastdds discovery -i`: 0 the primary, 1 the backup
};

struct Deployment {
  std::string file, description;
  std::vector<DeploymentHost> hosts;  // in the file's order
  std::string orchestrator;           // the host `landsim run --deployment` runs on
  DiscoveryServer primary;
  std::optional<DiscoveryServer> backup;
  std::string transport = "udp";      // between hosts (UDPv4; TCP is not built: docs/deployment.md)
  double lease = 10.0;                // s: a participant not heard from for this long is gone
  int domain = 0;                     // the DDS domain of the deployment's runs (one run at a time)

  const DeploymentHost* host(const std::string& name) const;  // none for a name not in the file
  const DeploymentHost* host_of(const std::string& service) const;  // the (first) host that runs a service; none if none
  std::vector<const DeploymentHost*> hosts_of(const std::string& service) const;  // every host that runs it
  // The host that runs the service for one of these vehicles (none given: for any); none if none.
  const DeploymentHost* host_of(const std::string& service, const std::vector<unsigned>& vehicles) const;
};

// The services a host may name (the topology's role names, given by the caller: this library knows no DDS), and
// those of them that serve each vehicle on its own and so may be split over hosts by vehicle (plant, autopilot,
// pilot: their --vehicles).
struct DeploymentServices {
  std::vector<std::string> known, per_vehicle;
};

// Reads and checks a deployment file. Throws InputError.
Deployment load_deployment(const std::string& file, const DeploymentServices& services);

}  // namespace landsim::sim
