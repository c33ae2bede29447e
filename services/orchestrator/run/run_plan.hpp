#pragma once
// A distributed run's plan, computed once before anything starts (docs/architecture.md "Processes"): the run's
// topology, which of its services are started here and which elsewhere (--without, --attach, a deployment's other
// hosts), each service's command line, the domain, the run's id and the manifest's lines. The lockstep master
// (lockstep_master.hpp) executes it.
#include <optional>
#include <string>
#include <vector>

#include "distributed.hpp"
#include "landsim/dds/topology.hpp"
#include "landsim/sim/deployment_file.hpp"
#include "launch.hpp"

namespace landsim::orchestrator {

struct RunPlan {
  std::optional<sim::Deployment> deployment;  // over hosts
  std::vector<std::string> hosts;             // the other hosts, whose `landsim host`s send their services' logs
  landsim::dds::Topology topology;
  std::vector<landsim::dds::Role> elsewhere;  // the roles started elsewhere, waited for
  std::string option;                         // what made them so: "--attach", "--deployment F", "--without a,b"
  int domain = 0;
  std::string scenario;                       // the scenario file, absolute
  std::string run_id;
  std::string secure;                         // the certificates' folder, absolute; empty: none
  std::vector<Launch> services;               // every service of the run, those elsewhere marked
  std::vector<std::string> manifest;          // the run folder's manifest lines of the distributed run
};

// Throws UsageError (a bad --without, a --secure folder without the run's identities) before anything starts. The
// services' checkpoint arguments are RunCheckpoints' (checkpoint.hpp) to add.
RunPlan plan_run(const sim::Scenario& s, const DistributedOptions& o);

}  // namespace landsim::orchestrator
