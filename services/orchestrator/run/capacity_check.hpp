#pragma once
// Before anything of a distributed run starts (issue 37, docs/runtime.md "What a run can hold"): the run's DDS
// profile must carry the scenario's vehicles on every keyed topic.
#include "distributed.hpp"

namespace landsim::orchestrator {

// Throws UsageError naming each limit of the profile file (LANDSIM_DDS_PROFILE or deploy/dds/landsim.xml) that the
// run exceeds, with its line.
void check_capacity(const sim::Scenario& s, const DistributedOptions& o);

}  // namespace landsim::orchestrator
