#include "topics_command.hpp"

#include <chrono>
#include <iostream>
#include <map>
#include <set>

#include "landsim/dds/participant.hpp"

namespace landsim::orchestrator {

namespace {

// "plant (pid 123 on vm)", or what a participant without landsim user data is.
std::string who(const dds::Roster& roster, const dds::ParticipantId& id) {
  const std::optional<dds::Member> m = roster.member(id);
  if (!m) return "a participant of another program";
  const std::string role = m->role ? dds::role_name(*m->role) : "no role";
  return m->name + (m->name == role ? "" : " (" + role + ")") + " pid " + std::to_string(m->pid) + " on " + m->host;
}

}  // namespace

int topics(const TopicsOptions& o) {
  dds::install_signal_handlers();
  dds::Participant p(o.domain, dds::Member::me(std::nullopt, "topics", ""));
  p.wait_until([] { return false; }, std::chrono::milliseconds(static_cast<long>(o.wait * 1000)));
  struct Row {
    std::set<std::string> types;
    std::multiset<std::string> writers, readers;
  };
  std::map<std::string, Row> rows;
  const std::map<std::string, dds::SeenEndpoint> seen = p.seen_endpoints();
  {
    std::lock_guard<std::mutex> lock(p.mutex());  // the roster's
    for (const auto& [guid, e] : seen) {
      Row& r = rows[e.topic];
      r.types.insert(e.type);
      (e.direction == dds::Direction::write ? r.writers : r.readers).insert(who(p.roster(), e.participant));
    }
  }
  if (rows.empty()) std::cout << "no topic on domain " << o.domain << " within " << o.wait << " s\n";
  for (const auto& [topic, r] : rows) {
    std::string types;
    for (const auto& t : r.types) types += (types.empty() ? "" : ", ") + t;
    std::cout << topic << "  [" << types << "]\n";
    for (const auto& w : r.writers) std::cout << "  writer: " << w << "\n";
    for (const auto& w : r.readers) std::cout << "  reader: " << w << "\n";
  }
  return 0;
}

}  // namespace landsim::orchestrator
