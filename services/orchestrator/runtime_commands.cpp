// The command lines of the commands whose work is in the distributed runtime's module (runtime_module.hpp):
// `landsim` parses them without loading DDS.
#include "echo_command.hpp"
#include "host_command.hpp"
#include "optimize_command.hpp"
#include "replay_command.hpp"
#include "resume_command.hpp"
#include "security_command.hpp"
#include "topics_command.hpp"

namespace landsim::orchestrator {

CLI::App* add_resume_command(CLI::App& app, ResumeOptions& o) {
  auto* cmd = app.add_subcommand("resume", "go on with a run started with --checkpoint-every from its last checkpoint");
  cmd->add_option("run", o.run, "the run folder (landsim run --out)")->required();
  cmd->add_flag("--quiet", o.quiet, "no progress lines");
  return cmd;
}

CLI::App* add_optimize_command(CLI::App& app, OptimizeOptions& o) {
  auto* cmd = app.add_subcommand("optimize", "send one request to landsim-trajopt and print the reply (docs/trajopt.md)");
  cmd->add_option("kind", o.kind, "ship_guidance | glideslope_capture | identify_criterion | desired_trajectory")
      ->required();
  cmd->add_option("--param,-p", o.params, "name=value (SI units), repeatable or comma-separated")->delimiter(',');
  cmd->add_option("--params-file", o.params_file, "YAML map of name: value")->check(CLI::ExistingFile);
  cmd->add_option("--record", o.record, "identify_criterion: CSV of t, 12 states, 4 controls")->check(CLI::ExistingFile);
  cmd->add_option("--scenario", o.scenario, "the scenario of the trajopt started here (desired_trajectory)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--domain", o.domain, "DDS domain id (default: a free one, with a trajopt of our own)")
      ->check(CLI::Range(0, 232));
  cmd->add_flag("--attach", o.attach, "require a trajopt already answering on --domain (start none)");
  cmd->add_option("--connect-timeout", o.connect_timeout, "s to look for a trajopt before starting one")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--timeout", o.timeout, "s to wait for the reply")->check(CLI::PositiveNumber);
  cmd->add_option("--trajectory-csv", o.trajectory_csv, "write the trajectory (t, x, y, z, heading) to this CSV");
  cmd->add_flag("--quiet", o.quiet, "no progress lines");
  return cmd;
}

CLI::App* add_security_permissions_command(CLI::App& app, SecurityPermissionsOptions& o) {
  auto* cmd = app.add_subcommand("security-permissions",
                                 "print an identity's DDS Security permissions from the topology (docs/security.md)");
  cmd->add_flag("--list", o.list, "print the identities a certificates folder holds, one a line");
  cmd->add_option("identity", o.identity, "a role (plant, …) or 'consumer'");
  cmd->add_option("--subject", o.subject, "the subject of the identity's certificate, RFC 2253 (CN=landsim-plant)");
  cmd->add_option("--not-before", o.not_before, "valid from, UTC (2026-12-16T17:00:00)");
  cmd->add_option("--not-after", o.not_after, "valid until, UTC");
  return cmd;
}

CLI::App* add_echo_command(CLI::App& app, EchoOptions& o) {
  auto* cmd = app.add_subcommand("echo", "print a live run's samples of a topic as JSON lines, never slowing the run "
                                         "(docs/topic-contract.md)");
  cmd->add_option("topic", o.topic, "vehicle_state, air_data, controls, vehicle_end, ship_state, event, step_grant, "
                                    "run_config, summary, service_log")
      ->required();
  cmd->add_option("--domain", o.domain, "the run's DDS domain id (landsim run --domain)")->required()->check(CLI::Range(0, 232));
  cmd->add_option("--vehicle", o.vehicle, "this vehicle's samples only")->check(CLI::PositiveNumber);
  cmd->add_option("--every", o.every, "every K-th sample")->check(CLI::PositiveNumber);
  cmd->add_option("--count", o.count, "stop after this many lines")->check(CLI::NonNegativeNumber);
  return cmd;
}

CLI::App* add_replay_command(CLI::App& app, ReplayOptions& o) {
  auto* cmd = app.add_subcommand("replay", "publish a run's recording (RUN_DIR/recording.db) again on its topics "
                                           "(docs/recording.md)");
  cmd->add_option("run", o.run, "the run folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--domain", o.domain, "the DDS domain id to publish on")->required()->check(CLI::Range(0, 232));
  cmd->add_option("--rate", o.rate, "pace: 1 as recorded, 2 twice as fast, 0 as fast as the readers take them")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--wait", o.wait, "s to wait for a first reader, and for the readers' acknowledgements at the end")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", o.quiet, "no progress lines");
  return cmd;
}

CLI::App* add_topics_command(CLI::App& app, TopicsOptions& o) {
  auto* cmd = app.add_subcommand("topics", "list a live run's topics, their types, writers and readers "
                                           "(docs/topic-contract.md)");
  cmd->add_option("--domain", o.domain, "the run's DDS domain id (landsim runs)")->required()->check(CLI::Range(0, 232));
  cmd->add_option("--wait", o.wait, "s of discovery before the listing")->check(CLI::PositiveNumber);
  return cmd;
}

CLI::App* add_host_command(CLI::App& app, HostOptions& o) {
  auto* cmd = app.add_subcommand(
      "host", "run one host of a deployment: its discovery servers, its services of a run (docs/deployment.md)");
  cmd->add_option("deployment", o.deployment, "the deployment file (deploy/deployments/)")->required();
  auto* host = cmd->add_option("--host", o.host, "the host of the file this machine is");
  auto* profile = cmd->add_flag("--profile", o.profile, "print the host's DDS profile (for LANDSIM_DDS_PROFILE) and end");
  auto* address =
      cmd->add_option("--address", o.address, "with --profile: for a machine outside the file at this IPv4 address")
          ->needs(profile)
          ->excludes(host);
  host->excludes(address);
  cmd->callback([host, address] {
    if (host->count() == 0 && address->count() == 0) throw CLI::RequiredError("--host");
  });
  cmd->add_option("--scenario", o.scenario, "start this host's services of the scenario's run (and end with them)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o.out, "the run folder of a recorder on this host (default: runs/<scenario's name>)");
  cmd->add_option("--domain", o.domain, "DDS domain id (default: the deployment file's)")->check(CLI::Range(0, 232));
  cmd->add_option("--logs", o.log_folder, "folder of the logs (default: OUT/<host> with --scenario, else the current one)");
  return cmd;
}

}  // namespace landsim::orchestrator
