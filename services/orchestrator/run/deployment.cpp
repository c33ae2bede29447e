#include "deployment.hpp"

#include <algorithm>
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
  sim::DeploymentServices services;
  for (dds::Role r : dds::every_service()) services.known.push_back(dds::role_name(r));
  // Those that every vehicle has, each process serving its share (--vehicles). Not the pilot: only the vehicles
  // with a pilot have one, and readiness asks a role's owners to cover every vehicle (docs/deployment.md).
  for (dds::Role r : {dds::Role::plant, dds::Role::autopilot}) services.per_vehicle.push_back(dds::role_name(r));
  return sim::load_deployment(file, services);
}

std::vector<Launch> place(const sim::Deployment& d, const std::string& here, const std::vector<Launch>& run,
                          const std::vector<unsigned>& vehicles) {
  std::vector<Launch> out;
  for (const Launch& l : run) {
    const std::string service = l.name();
    const std::vector<const sim::DeploymentHost*> hosts = d.hosts_of(service);
    if (hosts.empty()) throw UsageError(d.file + ": no host runs the " + service + " this scenario's run has");
    for (unsigned v : vehicles)
      if (std::none_of(hosts.begin(), hosts.end(), [&](const auto* h) { return h->serves(service, v); }))
        throw UsageError(d.file + ": no host runs the " + service + " of vehicle " + std::to_string(v));
    bool elsewhere = false;
    for (const sim::DeploymentHost* h : hosts) {
      const auto share = h->vehicles.find(service);
      if (share != h->vehicles.end())
        for (unsigned v : share->second)
          if (std::find(vehicles.begin(), vehicles.end(), v) == vehicles.end())
            throw UsageError(d.file + ": host " + h->name + "'s " + service + " serves vehicle " + std::to_string(v) +
                             ", which the scenario does not have");
      if (h->name != here) {
        elsewhere = true;
        continue;
      }
      Launch mine = l;
      mine.elsewhere = false;
      if (share != h->vehicles.end()) {
        std::string ids;
        for (unsigned v : share->second) ids += (ids.empty() ? "" : ",") + std::to_string(v);
        mine.args.insert(mine.args.end(), {"--vehicles", ids});
      }
      out.push_back(mine);
    }
    if (elsewhere) {
      out.push_back(l);
      out.back().elsewhere = true;
    }
  }
  return out;
}

std::vector<std::string> other_hosts(const sim::Deployment& d, const dds::Topology& run) {
  std::vector<std::string> out;
  for (dds::Role r : run.services())
    for (const sim::DeploymentHost* h : d.hosts_of(dds::role_name(r)))
      if (h->name != d.orchestrator && std::find(out.begin(), out.end(), h->name) == out.end()) out.push_back(h->name);
  return out;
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
    std::cerr << "landsim: host " << h.name << ": " << (s->id == 0 ? "primary" : "backup") << " discovery server on "
              << s->address << ":" << s->port << " (" << log_folder << "/" << name << ".log)" << std::endl;
    ++started;
  }
  return started;
}

}  // namespace landsim::orchestrator
