#pragma once
// What `landsim host` and `landsim run --deployment` share (docs/deployment.md): the deployment file read with the
// topology's service names, a host's DDS profile written for its processes, its discovery servers started.
#include <string>

#include "landsim/dds/topology.hpp"
#include "landsim/sim/deployment_file.hpp"
#include "launch.hpp"
#include "processes.hpp"

namespace landsim::orchestrator {

sim::Deployment load_deployment(const std::string& file);
// The host of the file named `name`; UsageError naming the hosts when there is none.
const sim::DeploymentHost& deployment_host(const sim::Deployment& d, const std::string& name);
// The host's DDS profile (libs/dds host_profile.hpp) from the project's.
std::string host_profile_text(const sim::Deployment& d, const sim::DeploymentHost& h);
// That profile written to folder/dds-<host>.xml, and made this process's (and its children's) LANDSIM_DDS_PROFILE.
std::string use_host_profile(const sim::Deployment& d, const sim::DeploymentHost& h, const std::string& folder);
// The run's services (launches()) over the hosts, seen from host `here`: a service placed here is started here, with
// --vehicles for its share of a service split by vehicle; one placed on other hosts is started elsewhere; a split
// one may be both. UsageError (naming the file) for a service of the run on no host, a vehicle of the run (`vehicles`)
// no host serves, or a share naming a vehicle the run does not have.
std::vector<Launch> place(const sim::Deployment& d, const std::string& here, const std::vector<Launch>& run,
                          const std::vector<unsigned>& vehicles);
// The hosts other than the orchestrator's that run a service of the run: theirs is a run over hosts (RunShape::hosts).
std::vector<std::string> other_hosts(const sim::Deployment& d, const dds::Topology& run);
// The discovery servers the file places on host h, started as children (logs in log_folder); how many.
int start_discovery_servers(const sim::Deployment& d, const sim::DeploymentHost& h, Processes& children,
                            const std::string& log_folder);

}  // namespace landsim::orchestrator
