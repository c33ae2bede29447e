#pragma once
// `landsim host DEPLOYMENT.yaml --host NAME [--scenario FILE [--out DIR]]` (issue 15, docs/deployment.md): what runs
// on one host of a deployment — the command an ssh line or a systemd unit calls on each machine. It starts the Fast
// DDS discovery servers the deployment places on this host (`fastdds discovery`, Debian's fastdds-tools). With
// --scenario it starts this host's services of that scenario's run too, on the deployment's domain, each joining the
// run of the domain's orchestrator (`landsim run FILE --deployment DEPLOYMENT.yaml` on the orchestrator's host), and
// ends when they have: 0 when each ended well, 1 naming those that did not. Without --scenario it serves discovery
// until stopped (SIGTERM, SIGINT). `--profile` prints the host's DDS profile instead (host_profile.hpp): what every
// process on the host loads through LANDSIM_DDS_PROFILE; `--profile --address A` instead of --host: the profile of
// a machine outside the file at address A (an external consumer joining the run through the discovery servers).
#include <CLI/CLI.hpp>

#include <string>

namespace landsim::orchestrator {

struct HostOptions {
  std::string deployment;  // the deployment file
  std::string host;        // a host of it
  bool profile = false;    // print the host's DDS profile and end
  std::string address;     // --profile for a machine outside the file, at this address (an external consumer's)
  std::string scenario;    // the run whose services to start here (none: discovery servers only)
  std::string out;         // the run folder of a recorder on this host (default: runs/<scenario's name>)
  std::string log_folder;  // the logs of what it starts (default: DIR/<host> for a run, the current folder else)
  int domain = -1;         // −1: the deployment's
};

CLI::App* add_host_command(CLI::App& app, HostOptions& o);
int host(const HostOptions& o);

}  // namespace landsim::orchestrator
