#include "run_plan.hpp"

#include <cstdio>
#include <filesystem>
#include <random>

#include "deployment.hpp"
#include "landsim/dds/participant.hpp"
#include "run_topology.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;

namespace {

// The run's id (RunConfig, every process's user data, the services' --run): the folder's name and a random part, so
// that two runs never share one, even of one folder.
std::string new_run_id(const std::string& out) {
  std::random_device random;
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "%08x", static_cast<unsigned>(random()));
  return (fs::path(out).filename().string() + "-").substr(0, 40) + suffix;
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
}

}  // namespace

RunPlan plan_run(const sim::Scenario& s, const DistributedOptions& o) {
  RunPlan plan;
  if (!o.deployment.empty()) plan.deployment = load_deployment(o.deployment);
  const auto& deployment = plan.deployment;
  if (deployment) plan.hosts = other_hosts(*deployment, services::run_topology(s));
  plan.topology = services::run_topology(s, !plan.hosts.empty());
  plan.elsewhere = started_elsewhere(plan.topology, o.without, o.attach);  // before anything starts
  plan.option = o.attach ? "--attach" : deployment ? "--deployment " + o.deployment : "--without " + join(o.without, ",");
  plan.domain = o.domain >= 0 ? o.domain : deployment ? deployment->domain : landsim::dds::reserve_domain();
  plan.scenario = fs::absolute(s.file).string();
  plan.run_id = new_run_id(o.out);
  plan.secure = o.secure.empty() ? "" : fs::absolute(o.secure).lexically_normal().string();
  if (!plan.secure.empty()) check_secure_folder(plan.topology, plan.secure);
  plan.services = launches(plan.topology, plan.elsewhere, plan.domain, plan.scenario, fs::absolute(o.out).string(),
                           plan.run_id, plan.secure);
  if (deployment) {  // over hosts: those of the other hosts are started elsewhere, some split between here and there
    plan.services = place(*deployment, deployment->orchestrator, plan.services, plan.topology.vehicles());
    for (const Launch& l : plan.services)
      if (l.elsewhere) plan.elsewhere.push_back(l.role);
  }
  add_replays(plan.services, o.replay);

  const std::string elsewhere_line =
      plan.elsewhere.empty() ? "none" : names(plan.services, true, " ") + " (" + plan.option + ")";
  plan.manifest = {"domain " + std::to_string(plan.domain), "run " + plan.run_id,
                   "services " + names(plan.services, false, " "), "started elsewhere " + elsewhere_line};
  for (const auto& r : o.replay) plan.manifest.push_back("replay " + r);
  if (landsim::dds::ros2_naming()) plan.manifest.push_back("dds naming ros2 (rt/ topics, dds_ types)");
  if (landsim::dds::type_information()) plan.manifest.push_back("dds type information (TypeLookup servers)");
  if (deployment)
    plan.manifest.push_back("deployment " + fs::absolute(o.deployment).string() + " (orchestrator on " +
                            deployment->orchestrator + ")");
  return plan;
}

}  // namespace landsim::orchestrator
