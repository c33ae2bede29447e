#include "landsim/dds/readiness.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace landsim::dds {

namespace {

std::string names(const std::vector<Role>& roles) {
  std::string out;
  for (Role r : roles) out += (out.empty() ? "" : ", ") + std::string(role_name(r));
  return out;
}

std::string mismatch(Role role, const std::string& what) {
  return std::string(role_name(role)) + ": " + what +
         " (the topology of libs/dds/src/topology.cpp and the service disagree)";
}

}  // namespace

Readiness::Readiness(const std::vector<const Endpoint*>& endpoints, Role role, const Topology& run, const Roster& roster)
    : roster_(roster), vehicles_(roster.me().vehicles.empty() ? run.vehicles() : roster.me().vehicles) {
  for (const Endpoint* e : endpoints) {
    if (!Topology::in_table(role, e->direction(), e->topic()))
      throw std::logic_error(mismatch(role, std::string("it ") + direction_name(e->direction()) + " " + e->topic() +
                                                ", which the table does not give the " + role_name(role)));
    needs_.push_back({e, run.peers(role, e->direction(), e->topic())});
  }
  for (Direction d : {Direction::write, Direction::read})
    for (const std::string& topic : run.topics(role, d))
      if (std::none_of(endpoints.begin(), endpoints.end(),
                       [&](const Endpoint* e) { return e->direction() == d && e->topic() == topic; }))
        throw std::logic_error(mismatch(role, std::string("the table says it ") + direction_name(d) + " " + topic +
                                                  " in this run, and it has no " +
                                                  (d == Direction::write ? "writer" : "reader") + " of it"));
}

std::vector<Role> Readiness::missing(const Need& n) const {
  const std::vector<ParticipantId> ids = n.endpoint->matched_participants();
  std::vector<Role> out;
  for (Role peer : n.peers) {
    bool every = false;  // an owner that serves every vehicle
    std::set<unsigned> served;
    for (const ParticipantId& id : ids)
      if (const Member* m = roster_.owning(id, peer)) {
        every = every || m->vehicles.empty() || vehicles_.empty();
        served.insert(m->vehicles.begin(), m->vehicles.end());
      }
    const bool covered = every || (!vehicles_.empty() && std::all_of(vehicles_.begin(), vehicles_.end(),
                                                                       [&](unsigned v) { return served.count(v); }));
    if (!covered) out.push_back(peer);
  }
  return out;
}

bool Readiness::matched() const {
  return std::all_of(needs_.begin(), needs_.end(), [&](const Need& n) { return missing(n).empty(); });
}

std::string Readiness::waiting_for() const {
  std::string out;
  for (const Need& n : needs_) {
    const std::vector<Role> absent = missing(n);
    if (absent.empty()) continue;
    out += (out.empty() ? "" : "; ") + std::string(n.endpoint->topic()) + ": no " +
           (n.endpoint->direction() == Direction::write ? "reader" : "writer") + " of " + names(absent) + " yet";
  }
  return out;
}

}  // namespace landsim::dds
