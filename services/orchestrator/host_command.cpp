#include "host_command.hpp"

#include <arpa/inet.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "landsim/dds/participant.hpp"
#include "landsim/sim/scenario.hpp"
#include "deployment.hpp"
#include "launch.hpp"
#include "run_topology.hpp"
#include "service_logs.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;

namespace {

// The run's services placed on this host (none without a scenario), checked before anything starts.
std::vector<Launch> services_here(const sim::Deployment& d, const sim::DeploymentHost& me, const std::string& scenario,
                                  int domain, const std::string& out) {
  std::vector<Launch> here;
  if (scenario.empty()) return here;
  const sim::Scenario s = sim::load_scenario(scenario);
  // No run id: each joins the run of the domain's orchestrator (roster.hpp).
  const dds::Topology run = services::run_topology(s);
  for (const Launch& l : place(d, me.name, launches(run, {}, domain, fs::absolute(scenario).string(), out, "", ""),
                               run.vehicles()))
    if (!l.elsewhere) here.push_back(l);
  return here;
}

}  // namespace

int host(const HostOptions& o) {
  const sim::Deployment d = load_deployment(o.deployment);
  if (!o.address.empty()) {  // a machine outside the file: a consumer of the run
    in_addr a{};
    if (inet_pton(AF_INET, o.address.c_str(), &a) != 1) throw UsageError("--address " + o.address + ": not an IPv4 address");
    sim::DeploymentHost outside;
    outside.name = "outside", outside.address = o.address;
    std::cout << host_profile_text(d, outside);
    return 0;
  }
  const sim::DeploymentHost& me = deployment_host(d, o.host);
  if (o.profile) {
    std::cout << host_profile_text(d, me);
    return 0;
  }
  const int domain = o.domain >= 0 ? o.domain : d.domain;
  const std::string out =
      o.scenario.empty() ? "" : fs::absolute(o.out.empty() ? "runs/" + fs::path(o.scenario).stem().string() : o.out).string();
  const std::vector<Launch> services = services_here(d, me, o.scenario, domain, out);
  const std::string logs = !o.log_folder.empty() ? o.log_folder : services.empty() ? "." : out + "/" + me.name;
  use_host_profile(d, me, logs);
  dds::install_signal_handlers();
  Processes children;
  const int servers = start_discovery_servers(d, me, children, logs);
  // With a run's services, this host is part of the run (Role::host): it forwards their logs to the orchestrator.
  std::optional<dds::Participant> participant;
  std::optional<LogForwarder> forwarder;
  if (!services.empty()) {
    participant.emplace(domain, dds::Member::me(dds::Role::host, me.name, ""));
    forwarder.emplace(*participant, me.name);
    for (const sim::DiscoveryServer* server : {&d.primary, d.backup ? &*d.backup : nullptr})
      if (server && server->host == me.name)
        forwarder->watch("discovery-" + std::to_string(server->id), logs + "/discovery-" + std::to_string(server->id) + ".log");
  }
  std::vector<pid_t> service_pids;
  for (const Launch& l : services) {
    children.spawn(l.name(), l.program, l.args, logs + "/" + l.name() + ".log");
    service_pids.push_back(children.children().back().pid);
    forwarder->watch(l.name(), logs + "/" + l.name() + ".log");
    std::cerr << "landsim: host " << me.name << ": " << l.command_line() << std::endl;
  }
  if (!servers && services.empty()) {
    std::cerr << "landsim: host " << me.name << ": nothing to run here (no discovery server, no --scenario)" << std::endl;
    return 0;
  }
  std::cerr << "landsim: host " << me.name << ": up" << (services.empty() ? " until stopped (SIGTERM)" : "")
            << std::endl;
  std::size_t ended = 0;
  std::string failed;
  while (!dds::stop_requested() && (services.empty() || ended < services.size())) {
    if (auto gone = children.reap()) {
      const bool service = std::find(service_pids.begin(), service_pids.end(), gone->pid) != service_pids.end();
      const bool well = WIFEXITED(gone->status) && WEXITSTATUS(gone->status) == 0;
      if (service) ++ended;
      // A dead discovery server is not restarted: the clients go on with the other one (docs/deployment.md).
      if (!service || !well)
        std::cerr << "landsim: host " << me.name << ": " << gone->name << " " << Processes::describe(*gone) << std::endl;
      if (service && !well) failed += (failed.empty() ? "" : ", ") + gone->name;
      if (service) forwarder->ended(gone->name);
      continue;
    }
    if (forwarder) forwarder->forward();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  children.stop_all(5.0);
  if (forwarder && !forwarder->finish(std::chrono::seconds(10)))
    std::cerr << "landsim: host " << me.name << ": the orchestrator did not take every log line in 10 s (they are in "
              << logs << ")\n";
  if (!failed.empty()) {
    std::cerr << "landsim: host " << me.name << ": did not end well: " << failed << " (logs in " << logs << ")\n";
    return 1;
  }
  return 0;
}

}  // namespace landsim::orchestrator
