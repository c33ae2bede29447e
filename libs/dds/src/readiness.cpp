#include "landsim/dds/readiness.hpp"

#include <algorithm>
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

Readiness::Readiness(const std::vector<const Endpoint*>& endpoints, Role role, const Topology& run) {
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

bool Readiness::matched() const {
  return std::all_of(needs_.begin(), needs_.end(), [](const Need& n) {
    return n.endpoint->matched() >= static_cast<int>(n.peers.size());
  });
}

std::string Readiness::waiting_for() const {
  std::string out;
  for (const Need& n : needs_) {
    const int have = n.endpoint->matched(), need = static_cast<int>(n.peers.size());
    if (have >= need) continue;
    out += (out.empty() ? "" : "; ") + std::string(n.endpoint->topic()) + ": " + std::to_string(have) + " of " +
           std::to_string(need) + (n.endpoint->direction() == Direction::write ? " readers (" : " writers (") +
           names(n.peers) + ")";
  }
  return out;
}

}  // namespace landsim::dds
