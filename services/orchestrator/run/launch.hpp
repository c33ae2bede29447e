#pragma once
// The services of a distributed run (docs/topic-contract.md "Starting a service by hand"): the run's topology less
// those started elsewhere (--without, --attach), and each one's command line — the same whether the orchestrator
// spawns it or prints it for a user to start by hand.
#include <string>
#include <vector>

#include "landsim/dds/topology.hpp"

namespace landsim::orchestrator {

// The service executable `landsim-<name>` next to this program (build/bin).
std::string service_path(const std::string& name);

struct Launch {
  landsim::dds::Role role;
  bool elsewhere;  // started by someone else (--without, --attach): the orchestrator waits for it
  std::string program;
  std::vector<std::string> args;
  std::string name() const { return landsim::dds::role_name(role); }
  std::string command_line() const;  // program and arguments, quoted for a shell where they need it
};

// The roles named by --without (every service with --attach), checked before anything starts: UsageError for a
// name that is no service, and for a service this run does not have.
std::vector<landsim::dds::Role> started_elsewhere(const landsim::dds::Topology& run,
                                                  const std::vector<std::string>& without, bool attach);

// Every service of the run: `landsim-<role> --domain N --scenario FILE --name <role> --run ID`, the recorder's with
// `--out DIR`, each with `--secure DIR` in a secure run (`secure` not empty).
std::vector<Launch> launches(const landsim::dds::Topology& run, const std::vector<landsim::dds::Role>& elsewhere,
                             int domain, const std::string& scenario, const std::string& out, const std::string& run_id,
                             const std::string& secure = "");

// A secure run's folder holds every file of the run's identities (UsageError naming the first missing one).
// `--replay SERVICE=RUN_DIR` (docs/recording.md): that service is given the run folder whose recording stands in for
// its output. UsageError for a service that cannot (all but the ship), one not in the run, or a folder without a
// recording.
void add_replays(std::vector<Launch>& services, const std::vector<std::string>& replays);
void check_secure_folder(const landsim::dds::Topology& run, const std::string& secure);

// The names of the launches started here (or elsewhere), "plant, atmosphere".
std::string names(const std::vector<Launch>& launches, bool elsewhere, const std::string& separator = ", ");

// "'ship'", "'autopilot' or 'recorder'".
std::string quoted_names(const std::vector<landsim::dds::Role>& roles);

}  // namespace landsim::orchestrator
