// One attempt of a distributed run (distributed.hpp): its plan computed, its folder and manifest written, this
// host's DDS profile and discovery servers in place over hosts, then the lockstep master executes the plan.
#include "distributed.hpp"

#include <filesystem>

#include "checkpoint.hpp"
#include "deployment.hpp"
#include "landsim/dds/service.hpp"
#include "lockstep_master.hpp"
#include "processes.hpp"
#include "run_folder.hpp"
#include "run_plan.hpp"

namespace landsim::orchestrator {

int run_attempt(const sim::Scenario& s, const DistributedOptions& o, bool& service_died) {
  RunPlan plan = plan_run(s, o);
  RunCheckpoints checkpoints(s, o, plan.topology);
  checkpoints.add_arguments(plan.services);
  std::filesystem::create_directories(o.out);
  write_manifest(o.out, s, "distributed", plan.manifest);

  landsim::dds::install_signal_handlers();
  // Over hosts: this host's profile for the orchestrator and its children, and the discovery servers placed here.
  Processes servers;
  if (plan.deployment) {
    const sim::DeploymentHost& here = deployment_host(*plan.deployment, plan.deployment->orchestrator);
    use_host_profile(*plan.deployment, here, o.out);
    start_discovery_servers(*plan.deployment, here, servers, o.out);
  }
  LockstepMaster master(s, o, plan, checkpoints, service_died);
  return master.run();
}

}  // namespace landsim::orchestrator
