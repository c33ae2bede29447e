#pragma once
// Who is on the run's domain, from discovery (docs/topic-contract.md "Ownership and liveness"): the participants
// that came, what they are (their Member, from user data), which of them own their role in the run and which
// have gone. One run per domain; a process of the run owns its role (for its vehicles) when it is the oldest
// claimant. A sample is the run's only when its writer is the owner of a role the topology table lets write the
// topic; the others — a second atmosphere, a second orchestrator, a program without a role — are refused, and
// every process learns of them (notices). A member of the run whose lease runs out (a process stopped, hung or
// unreachable) or that leaves is a notice too. Not thread-safe: the participant's lock guards it.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "landsim/dds/member.hpp"

namespace landsim::dds {

using ParticipantId = std::array<std::uint8_t, 12>;  // a DDS GUID prefix

enum class Departure { left, lease_expired };
enum class Verdict { unknown, accepted, refused };

struct Notice {
  // unreachable: every discovery server this process knew is gone (a deployment's host cut off: docs/deployment.md).
  enum class Kind { duplicate, gone, refused_writer, unreachable } kind;
  Member who;
  Member owner;  // duplicate: the one that owns the role
  std::string topic;  // refused_writer: what it wrote
  Departure how = Departure::left;
  std::string text() const;
};

// Whether a participant is a discovery server (`fastdds discovery -i ID`'s GUID prefix).
bool is_discovery_server(const ParticipantId& id);

class Roster {
 public:
  explicit Roster(Member me);

  const Member& me() const { return me_; }
  // This process's own participant: its samples (intra-process) are its own.
  void set_self(const ParticipantId& id) { self_ = id; }
  // Discovery of a participant (member: nullopt for a foreign one) and its departure.
  void arrived(const ParticipantId& id, const std::optional<Member>& member);
  void departed(const ParticipantId& id, Departure how);
  // Whether a sample on `topic` from participant `id` is the run's (unknown: not discovered yet, keep it).
  Verdict writer(const ParticipantId& id, std::string_view topic) const;
  // A refused sample: one notice per writer and topic.
  void refused(const ParticipantId& id, std::string_view topic);
  // Whether participant `id` is the owner of `role` in this run (readiness matches owners only).
  bool owns(const ParticipantId& id, Role role) const;
  // The owner's Member when participant `id` owns `role` (its vehicles: which of the role's vehicles it owns).
  const Member* owning(const ParticipantId& id, Role role) const;
  std::optional<Member> owner(Role role) const;  // this process included
  // What participant `id` is (nullopt: not discovered, or not a landsim process).
  std::optional<Member> member(const ParticipantId& id) const;
  bool i_am_duplicate() const { return duplicate_of_.has_value(); }
  // What happened since the last call.
  std::vector<Notice> take_notices();

 private:
  struct Entry {
    std::optional<Member> member;
    bool alive = true;
    bool duplicate = false;
  };
  bool of_run(const Entry& e) const;
  void settle();  // adopt the run of the oldest orchestrator; mark the younger claimants duplicates

  Member me_;
  std::optional<ParticipantId> self_;
  std::optional<Member> duplicate_of_;  // this process is the younger claimant of its role
  std::map<ParticipantId, Entry> entries_;
  std::set<std::pair<ParticipantId, std::string>> refused_;
  std::vector<Notice> notices_;
};

}  // namespace landsim::dds
