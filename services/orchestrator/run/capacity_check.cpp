// `landsim run`'s question before anything starts (issue 37, docs/runtime.md "What a run can hold"): can the run's
// DDS profile carry the scenario's vehicles on every keyed topic?
#include "capacity_check.hpp"

#include "landsim/dds/capacity.hpp"
#include "landsim/dds/participant.hpp"
#include "landsim/dds/topology.hpp"
#include "deployment.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {

void check_capacity(const sim::Scenario& s, const DistributedOptions& o) {
  landsim::dds::RunSize size;
  size.vehicles = s.vehicles.size();
  // Over hosts, each host's `landsim host` forwards its services' logs, a key each, and its own last sample: at most
  // every service and one more, a host.
  if (!o.deployment.empty())
    size.log_streams = load_deployment(o.deployment).hosts.size() * (landsim::dds::every_service().size() + 1);
  const auto shortfalls = landsim::dds::capacity_shortfalls(landsim::dds::profile_file(), size);
  if (shortfalls.empty()) return;
  std::string text = "the DDS profile cannot carry this run's " + std::to_string(size.vehicles) + " vehicles:";
  for (const auto& why : shortfalls) text += "\n  " + why;
  throw UsageError(text + "\n(raise these limits in the profile, or fly fewer vehicles: docs/runtime.md \"What a run can hold\")");
}

}  // namespace landsim::orchestrator
