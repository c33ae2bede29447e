#pragma once
// `landsim host DEPLOYMENT.yaml --host NAME` (issue 15, docs/deployment.md): what runs on one host of a deployment,
// the command a systemd unit or an ssh line calls on each machine. It starts the Fast DDS discovery servers the
// deployment places on this host (`fastdds discovery`, from Debian's fastdds-tools) and supervises them until it is
// stopped (SIGTERM, SIGINT), then stops them. `--profile` prints the host's DDS profile instead (host_profile.hpp):
// what every process on the host loads through LANDSIM_DDS_PROFILE, an external consumer's too.
#include <CLI/CLI.hpp>

#include <string>

namespace landsim::orchestrator {

struct HostOptions {
  std::string deployment;  // the deployment file
  std::string host;        // a host of it
  bool profile = false;    // print the host's DDS profile and end
  std::string log_folder;  // the discovery servers' logs (default: the current folder)
};

CLI::App* add_host_command(CLI::App& app, HostOptions& o);
// 0 when stopped; 1 when a discovery server could not start or died; InputError / UsageError for a bad file or host.
int host(const HostOptions& o);

}  // namespace landsim::orchestrator
