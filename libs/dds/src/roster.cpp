#include "landsim/dds/roster.hpp"

#include <algorithm>
#include <iterator>

#include "landsim/dds/topics.hpp"

namespace landsim::dds {

namespace {

// The older of two claimants owns the role (ties: the lower pid; one host's clock orders its processes).
bool older(const Member& a, const Member& b) { return a.since != b.since ? a.since < b.since : a.pid < b.pid; }

// Two claimants of one place: the same role in the same run for a common vehicle — or, for `landsim host`, the same
// host name.
bool same_slot(const Member& a, const Member& b) {
  return a.role && b.role && *a.role == *b.role && same_run(a, b) &&
         (*a.role == Role::host ? a.name == b.name : overlap(a, b));
}

// trajopt serves any client (landsim optimize, tests, tools): its request and reply topics are open
// (docs/trajopt.md); every other topic is the run's.
bool open_topic(std::string_view topic) {
  return topic == Topic<landsim::msg::OptimizationRequest>::name || topic == Topic<landsim::msg::OptimizationReply>::name;
}

}  // namespace

std::string Notice::text() const {
  switch (kind) {
    case Kind::duplicate:
      return "a second '" + std::string(role_name(*who.role)) + "', " + who.describe() + ", beside the run's " +
             owner.describe() + ": refused";
    case Kind::gone:
      return who.describe() + (how == Departure::left ? " left the run"
                                                      : " stopped answering: its DDS lease ran out (stopped, hung, "
                                                        "crashed or unreachable)");
    case Kind::unreachable:
      return "every discovery server of the deployment stopped answering (this host cut off, or the servers gone)";
    case Kind::refused_writer:
      return "refused what " + who.describe() + " wrote on " + topic +
             (who.role ? " (not the owner of a role that writes it)" : " (no landsim role)");
  }
  return {};
}

Roster::Roster(Member me) : me_(std::move(me)) {}

bool is_discovery_server(const ParticipantId& id) {
  // Fast DDS's well-known server prefix, 44.53.ID.5f.45.50.52.4f.53.49.4d.41 (host_profile.hpp).
  static constexpr std::uint8_t kTail[] = {0x5f, 0x45, 0x50, 0x52, 0x4f, 0x53, 0x49, 0x4d, 0x41};
  return id[0] == 0x44 && id[1] == 0x53 && std::equal(std::begin(kTail), std::end(kTail), id.begin() + 3);
}

bool Roster::of_run(const Entry& e) const { return e.member && e.member->role && same_run(*e.member, me_); }

void Roster::arrived(const ParticipantId& id, const std::optional<Member>& member) {
  if (member && member->pid == me_.pid && member->since == me_.since) return;  // this process itself
  Entry& e = entries_[id];
  e.member = member;
  e.alive = true;
  settle();
}

void Roster::departed(const ParticipantId& id, Departure how) {
  const auto it = entries_.find(id);
  if (it == entries_.end() || !it->second.alive) return;
  it->second.alive = false;
  if (is_discovery_server(id) && how == Departure::lease_expired) {
    bool any = false;
    for (const auto& [other, e] : entries_) any = any || (e.alive && is_discovery_server(other));
    if (!any) notices_.push_back({Notice::Kind::unreachable, {}, {}, {}, how});
  }
  if (of_run(it->second) && !it->second.duplicate)
    notices_.push_back({Notice::Kind::gone, *it->second.member, {}, {}, how});
}

void Roster::settle() {
  // A process started without a run id joins the run of the oldest orchestrator on the domain.
  if (me_.run.empty() && me_.role != Role::orchestrator) {
    const Member* oldest = nullptr;
    for (const auto& [id, e] : entries_)
      if (e.alive && e.member && e.member->role == Role::orchestrator && !e.member->run.empty() &&
          (!oldest || older(*e.member, *oldest)))
        oldest = &*e.member;
    if (oldest) me_.run = oldest->run;
  }
  // One run per domain: a second orchestrator is a claimant of the orchestrator's role whatever its run.
  const auto rival = [&](const Member& a, const Member& b) {
    return same_slot(a, b) || (a.role == Role::orchestrator && b.role == Role::orchestrator);
  };
  for (auto& [id, e] : entries_) {
    if (e.duplicate || !e.alive || !e.member || !e.member->role) continue;
    if (!of_run(e) && e.member->role != Role::orchestrator) continue;
    if (!duplicate_of_ && rival(me_, *e.member) && older(me_, *e.member)) {
      e.duplicate = true;
      notices_.push_back({Notice::Kind::duplicate, *e.member, me_, {}, {}});
      continue;
    }
    for (const auto& [other_id, o] : entries_)
      if (other_id != id && o.alive && !o.duplicate && o.member && rival(*o.member, *e.member) &&
          older(*o.member, *e.member)) {
        e.duplicate = true;
        notices_.push_back({Notice::Kind::duplicate, *e.member, *o.member, {}, {}});
        break;
      }
  }
  if (!duplicate_of_ && me_.role)
    for (const auto& [id, e] : entries_)
      if (e.alive && !e.duplicate && e.member && rival(*e.member, me_) && older(*e.member, me_)) {
        duplicate_of_ = *e.member;
        notices_.push_back({Notice::Kind::duplicate, me_, *e.member, {}, {}});
        break;
      }
}

Verdict Roster::writer(const ParticipantId& id, std::string_view topic) const {
  if (open_topic(topic) || id == self_) return Verdict::accepted;
  const auto it = entries_.find(id);
  if (it == entries_.end()) return Verdict::unknown;
  const Entry& e = it->second;
  if (!of_run(e) || e.duplicate || !Topology::in_table(*e.member->role, Direction::write, topic)) return Verdict::refused;
  return Verdict::accepted;
}

void Roster::refused(const ParticipantId& id, std::string_view topic) {
  if (!refused_.insert({id, std::string(topic)}).second) return;
  const auto it = entries_.find(id);
  Member who;
  if (it != entries_.end() && it->second.member) who = *it->second.member;
  else who.name = "a participant without landsim user data";
  if (it != entries_.end() && it->second.duplicate) return;  // told already, as a duplicate
  notices_.push_back({Notice::Kind::refused_writer, who, {}, std::string(topic), {}});
}

bool Roster::owns(const ParticipantId& id, Role role) const { return owning(id, role) != nullptr; }

const Member* Roster::owning(const ParticipantId& id, Role role) const {
  const auto it = entries_.find(id);
  const bool owner = it != entries_.end() && it->second.alive && !it->second.duplicate && of_run(it->second) &&
                     it->second.member->role == role;
  return owner ? &*it->second.member : nullptr;
}

std::optional<Member> Roster::member(const ParticipantId& id) const {
  const auto it = entries_.find(id);
  return it == entries_.end() ? std::nullopt : it->second.member;
}

std::optional<Member> Roster::owner(Role role) const {
  if (me_.role == role && !duplicate_of_) return me_;
  for (const auto& [id, e] : entries_)
    if (e.alive && !e.duplicate && of_run(e) && e.member->role == role) return *e.member;
  return std::nullopt;
}

std::vector<Notice> Roster::take_notices() {
  std::vector<Notice> out;
  out.swap(notices_);
  return out;
}

}  // namespace landsim::dds
