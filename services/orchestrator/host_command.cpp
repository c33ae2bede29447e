#include "host_command.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "landsim/dds/host_profile.hpp"
#include "landsim/dds/participant.hpp"
#include "landsim/dds/topology.hpp"
#include "landsim/sim/deployment_file.hpp"
#include "processes.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {
namespace {

std::vector<std::string> service_names() {
  std::vector<std::string> out;
  for (auto r : {dds::Role::plant, dds::Role::atmosphere, dds::Role::ship, dds::Role::autopilot, dds::Role::pilot,
                 dds::Role::recorder, dds::Role::trajopt})
    out.push_back(dds::role_name(r));
  return out;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the DDS profile '" + path + "'");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The host's network in the deployment: its address, the servers (primary first), the lease.
dds::HostNetwork host_network(const sim::Deployment& d, const sim::DeploymentHost& h) {
  dds::HostNetwork n{h.address, {{d.primary.address, d.primary.port, d.primary.id}}, d.lease};
  if (d.backup) n.servers.push_back({d.backup->address, d.backup->port, d.backup->id});
  return n;
}

}  // namespace

int host(const HostOptions& o) {
  const sim::Deployment d = sim::load_deployment(o.deployment, service_names());
  const sim::DeploymentHost* me = d.host(o.host);
  if (!me) {
    std::string names;
    for (const auto& h : d.hosts) names += (names.empty() ? "" : ", ") + h.name;
    throw UsageError("--host " + o.host + ": not a host of " + o.deployment + " (its hosts: " + names + ")");
  }
  const std::string profile = dds::host_profile(file_text(dds::profile_file()), host_network(d, *me));
  if (o.profile) {
    std::cout << profile;
    return 0;
  }
  std::vector<sim::DiscoveryServer> servers;
  for (const auto* s : {&d.primary, d.backup ? &*d.backup : nullptr})
    if (s && s->host == me->name) servers.push_back(*s);
  const std::string logs = o.log_folder.empty() ? "." : o.log_folder;
  std::filesystem::create_directories(logs);
  dds::install_signal_handlers();
  Processes children;
  for (const auto& s : servers) {
    const std::string name = "discovery-" + std::to_string(s.id);
    children.spawn(name, "/usr/bin/fastdds",
                   {"discovery", "-i", std::to_string(s.id), "-l", s.address, "-p", std::to_string(s.port)},
                   logs + "/" + name + ".log");
    std::cout << "landsim host " << me->name << ": " << (s.id == 0 ? "primary" : "backup") << " discovery server on "
              << s.address << ":" << s.port << " (" << logs << "/" << name << ".log)" << std::endl;
  }
  std::cout << "landsim host " << me->name << ": " << (servers.empty() ? "no discovery server here; " : "")
            << "up until stopped (SIGTERM)" << std::endl;
  while (!dds::stop_requested()) {
    if (auto gone = children.reap()) {
      // A dead server is not restarted: the clients go on with the other one (docs/deployment.md "Discovery").
      std::cerr << "landsim host " << me->name << ": " << gone->name << " " << Processes::describe(*gone) << std::endl;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  children.stop_all(5.0);
  return 0;
}

}  // namespace landsim::orchestrator
