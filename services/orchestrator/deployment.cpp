#include "deployment.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "landsim/dds/host_profile.hpp"
#include "landsim/dds/participant.hpp"
#include "landsim/sim/output_file.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {

sim::Deployment load_deployment(const std::string& file) {
  std::vector<std::string> services;
  for (dds::Role r : dds::every_service()) services.push_back(dds::role_name(r));
  return sim::load_deployment(file, services);
}

const sim::DeploymentHost& deployment_host(const sim::Deployment& d, const std::string& name) {
  if (const sim::DeploymentHost* h = d.host(name)) return *h;
  std::string names;
  for (const auto& h : d.hosts) names += (names.empty() ? "" : ", ") + h.name;
  throw UsageError("host '" + name + "' is not a host of " + d.file + " (its hosts: " + names + ")");
}

std::string host_profile_text(const sim::Deployment& d, const sim::DeploymentHost& h) {
  dds::HostNetwork n{h.address, {{d.primary.address, d.primary.port, d.primary.id}}, d.lease};
  if (d.backup) n.servers.push_back({d.backup->address, d.backup->port, d.backup->id});
  std::ifstream in(dds::profile_file());
  if (!in) throw std::runtime_error("cannot read the DDS profile '" + dds::profile_file() + "'");
  std::stringstream base;
  base << in.rdbuf();
  return dds::host_profile(base.str(), n);
}

std::string use_host_profile(const sim::Deployment& d, const sim::DeploymentHost& h, const std::string& folder) {
  const std::string text = host_profile_text(d, h);  // from the project's profile, before this one is in use
  std::filesystem::create_directories(folder);
  const std::string file = std::filesystem::absolute(folder + "/dds-" + h.name + ".xml").string();
  sim::write_atomically(file, text);
  setenv("LANDSIM_DDS_PROFILE", file.c_str(), 1);
  return file;
}

int start_discovery_servers(const sim::Deployment& d, const sim::DeploymentHost& h, Processes& children,
                            const std::string& log_folder) {
  int started = 0;
  for (const sim::DiscoveryServer* s : {&d.primary, d.backup ? &*d.backup : nullptr}) {
    if (!s || s->host != h.name) continue;
    const std::string name = "discovery-" + std::to_string(s->id);
    std::filesystem::create_directories(log_folder);
    // The server itself: `fastdds discovery` is a Python front-end whose child outlives a SIGTERM to it.
    children.spawn(name, "/usr/bin/fast-discovery-server",
                   {"-i", std::to_string(s->id), "-l", s->address, "-p", std::to_string(s->port)},
                   log_folder + "/" + name + ".log");
    std::cout << "landsim: host " << h.name << ": " << (s->id == 0 ? "primary" : "backup") << " discovery server on "
              << s->address << ":" << s->port << " (" << log_folder << "/" << name << ".log)" << std::endl;
    ++started;
  }
  return started;
}

}  // namespace landsim::orchestrator
