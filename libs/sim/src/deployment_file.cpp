#include "landsim/sim/deployment_file.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "fields.hpp"

namespace landsim::sim {
namespace {

std::string list_of(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

bool is_name(const std::string& s) { return std::regex_match(s, std::regex("[A-Za-z][A-Za-z0-9_-]{0,31}")); }

// A dotted IPv4 address of a host (not a network's, broadcast or multicast one).
bool is_host_address(const std::string& s) {
  in_addr a{};
  if (inet_pton(AF_INET, s.c_str(), &a) != 1) return false;
  const unsigned first = ntohl(a.s_addr) >> 24, last = ntohl(a.s_addr) & 0xff;
  return first != 0 && first < 224 && last != 0 && last != 255;
}

// `vehicles: {plant: [1, 2]}`: which vehicles the host's share of a split service serves.
void read_vehicles(Fields& f, DeploymentHost& h, const DeploymentServices& known) {
  if (!f.has("vehicles")) return;
  Fields v = f.child("vehicles");
  for (const std::string& service : v.keys()) {
    if (std::find(known.per_vehicle.begin(), known.per_vehicle.end(), service) == known.per_vehicle.end())
      throw v.error(service, "only " + list_of(known.per_vehicle) + " may be split over hosts by vehicle");
    if (!h.runs(service)) throw v.error(service, "'" + service + "' is not among this host's services");
    std::vector<unsigned>& ids = h.vehicles[service];
    for (double id : v.list_of_numbers(service)) {
      if (id != std::floor(id) || id < 1 || id > 1e6) throw v.error(service, "give vehicle ids, whole numbers ≥ 1");
      if (std::find(ids.begin(), ids.end(), static_cast<unsigned>(id)) != ids.end())
        throw v.error(service, "vehicle " + std::to_string(static_cast<unsigned>(id)) + " is named twice");
      ids.push_back(static_cast<unsigned>(id));
    }
    if (ids.empty()) throw v.error(service, "give the vehicles it serves here (or leave it out: all of them)");
  }
  v.finish();
}

DeploymentHost read_host(Fields& f, const DeploymentServices& services) {
  const std::vector<std::string>& known = services.known;
  DeploymentHost h;
  h.line = f.line();
  h.name = f.text("name");
  if (!is_name(h.name)) throw f.error("name", "'" + h.name + "' is not a name: a letter, then letters, digits, _ or -");
  h.address = f.text("address");
  if (!is_host_address(h.address))
    throw f.error("address", "'" + h.address + "' is not a host's IPv4 address (dotted, e.g. 10.237.0.1)");
  h.services = f.list_of_words("services");
  for (const auto& s : h.services)
    if (std::find(known.begin(), known.end(), s) == known.end())
      throw f.error("services", "'" + s + "' is not a service (the services: " + list_of(known) + ")");
  for (std::size_t i = 0; i < h.services.size(); ++i)
    if (std::count(h.services.begin(), h.services.end(), h.services[i]) > 1)
      throw f.error("services", "'" + h.services[i] + "' is named twice");
  read_vehicles(f, h, services);
  f.finish();
  return h;
}

DiscoveryServer read_server(Fields& f, const Deployment& d, int id) {
  DiscoveryServer s;
  s.id = id;
  s.host = f.text("host");
  const DeploymentHost* h = d.host(s.host);
  if (!h) throw f.error("host", "no host '" + s.host + "' in the file's hosts");
  s.address = h->address;
  const double port = f.quantity_or("port", Dimension::kNone, 11811 + id);
  if (port != std::floor(port) || port < 1024 || port > 65535)
    throw f.error("port", "give a UDP port from 1024 to 65535");
  s.port = static_cast<int>(port);
  f.finish();
  return s;
}

}  // namespace

const DeploymentHost* Deployment::host(const std::string& name) const {
  for (const auto& h : hosts)
    if (h.name == name) return &h;
  return nullptr;
}

bool DeploymentHost::runs(const std::string& service) const {
  return std::find(services.begin(), services.end(), service) != services.end();
}

bool DeploymentHost::serves(const std::string& service, unsigned vehicle) const {
  if (!runs(service)) return false;
  const auto it = vehicles.find(service);
  return it == vehicles.end() || std::find(it->second.begin(), it->second.end(), vehicle) != it->second.end();
}

const DeploymentHost* Deployment::host_of(const std::string& service) const { return host_of(service, {}); }

std::vector<const DeploymentHost*> Deployment::hosts_of(const std::string& service) const {
  std::vector<const DeploymentHost*> out;
  for (const auto& h : hosts)
    if (h.runs(service)) out.push_back(&h);
  return out;
}

const DeploymentHost* Deployment::host_of(const std::string& service, const std::vector<unsigned>& vehicles) const {
  for (const DeploymentHost* h : hosts_of(service))
    if (vehicles.empty() || std::any_of(vehicles.begin(), vehicles.end(), [&](unsigned v) { return h->serves(service, v); }))
      return h;
  return nullptr;
}

Deployment load_deployment(const std::string& file, const DeploymentServices& known_services) {
  Fields root = load_yaml(file);
  Deployment d;
  d.file = file;
  d.description = root.text_or("description", "");
  for (Fields& f : root.list("hosts")) {
    DeploymentHost h = read_host(f, known_services);
    if (d.host(h.name)) throw f.error("name", "a second host named '" + h.name + "'");
    for (const auto& other : d.hosts) {
      if (other.address == h.address) throw f.error("address", h.address + " is host '" + other.name + "''s already");
      for (const auto& s : h.services) {
        if (!other.runs(s)) continue;
        // On two hosts only as shares of a split service: each with its vehicles, none on both.
        const auto mine = h.vehicles.find(s);
        if (mine == h.vehicles.end() || !other.vehicles.count(s))
          throw f.error("services", "'" + s + "' runs on host '" + other.name + "' already" +
                                        (std::find(known_services.per_vehicle.begin(), known_services.per_vehicle.end(),
                                                   s) != known_services.per_vehicle.end()
                                             ? " (to split it by vehicle, give each host its vehicles)"
                                             : ""));
        for (unsigned v : mine->second)
          if (other.serves(s, v))
            throw f.error("vehicles", "vehicle " + std::to_string(v) + "'s " + s + " runs on host '" + other.name +
                                          "' already");
      }
    }
    d.hosts.push_back(std::move(h));
  }
  if (d.hosts.empty()) throw root.error("hosts", "give at least one host");
  d.orchestrator = root.text("orchestrator");
  if (!d.host(d.orchestrator)) throw root.error("orchestrator", "no host '" + d.orchestrator + "' in the file's hosts");
  Fields discovery = root.child("discovery");
  Fields primary = discovery.child("primary");
  d.primary = read_server(primary, d, 0);
  if (discovery.has("backup")) {
    Fields backup = discovery.child("backup");
    d.backup = read_server(backup, d, 1);
    if (d.backup->host == d.primary.host && d.backup->port == d.primary.port)
      throw backup.error("port", "the backup must listen elsewhere than the primary (" + d.primary.host + ":" +
                                     std::to_string(d.primary.port) + ")");
  }
  discovery.finish();
  d.transport = root.choice("transport", {"udp"}, "udp");
  d.lease = root.has("lease") ? root.positive("lease", Dimension::kTime) : 10.0;
  const double domain = root.quantity_or("domain", Dimension::kNone, 0);
  if (domain != std::floor(domain) || domain < 0 || domain > 232) throw root.error("domain", "give a DDS domain id, 0 to 232");
  d.domain = static_cast<int>(domain);
  root.finish();
  return d;
}

}  // namespace landsim::sim
