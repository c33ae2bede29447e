#pragma once
// Who a participant is (docs/topic-contract.md "Ownership and liveness"): every landsim process tells its role,
// name, run, host, pid, start time and the vehicles it serves in its DDS participant's user data, so that every
// other process knows from discovery alone whom a sample comes from, who owns a role and who has gone.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "landsim/dds/topology.hpp"

namespace landsim::dds {

struct Member {
  std::optional<Role> role;       // none: not a process of a run's topology (a consumer, a tool)
  std::string name;               // its --name
  std::string run;                // the run id it belongs to; empty: it joins the run it meets
  std::string host;
  long pid = 0;
  long long since = 0;            // when it started, ns since the epoch: the older of two claimants owns the role
  std::vector<unsigned> vehicles; // the vehicles it serves; empty: all

  // This process, in `role` (none for tools), of `run`, serving `vehicles` ("1,2"; empty: all).
  static Member me(std::optional<Role> role, const std::string& name, const std::string& run,
                   const std::string& vehicles = "");
  std::string describe() const;  // "'plant' (pid 123 on host h)"
};

// "landsim/1;role=plant;name=plant;run=…;host=…;pid=123;since=…;vehicles=1,2": a text any vendor can write
// (the Cyclone programs of tests/interop do).
std::vector<std::uint8_t> user_data(const Member& m);
// Not a landsim participant (no or foreign user data): nullopt.
std::optional<Member> member_of(const std::vector<std::uint8_t>& user_data);

// "1,2" → {1, 2} (the --vehicles of a service; empty: none, which means all).
std::vector<unsigned> vehicle_list(const std::string& text);

// Whether two members belong to one run (an empty run id joins any) and whether their vehicles overlap.
bool same_run(const Member& a, const Member& b);
bool overlap(const Member& a, const Member& b);

}  // namespace landsim::dds
