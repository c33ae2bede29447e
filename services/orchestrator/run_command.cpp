#include "run_command.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "landsim/sim/background_csv_writer.hpp"
#include "landsim/sim/desired_trajectory.hpp"
#include "landsim/sim/output_file.hpp"
#include "landsim/sim/scenario.hpp"
#include "landsim/sim/scenario_overrides.hpp"
#include "run_folder.hpp"
#include "runtime_module.hpp"

namespace landsim::orchestrator {
namespace {

// The options of a distributed run, which an in-process run refuses: it has no processes to pace, attach, place or
// restart.
void add_distributed_options(CLI::App* cmd, CLI::Option* in_process, RunOptions& o) {
  DistributedOptions& dist = o.distributed;
  std::vector<CLI::Option*> distributed_only{
      cmd->add_option("--realtime", dist.realtime, "pace the run at this multiple of real time (0: as fast as possible)")
          ->check(CLI::NonNegativeNumber),
      cmd->add_option("--window", dist.window, "lockstep window W, frames")->check(CLI::Range(1, 10000))};
  auto* attach = cmd->add_flag("--attach", dist.attach, "spawn no service: attach to ones started on --domain (--without all)");
  auto* without = cmd->add_option("--without", dist.without, "services started elsewhere, comma-separated: wait for them")
                      ->delimiter(',');
  distributed_only.push_back(
      cmd->add_option("--connect-timeout", dist.connect_timeout, "s to wait for the services started elsewhere")
          ->check(CLI::PositiveNumber));
  auto* domain = cmd->add_option("--domain", dist.domain, "DDS domain id (default: a free one)")->check(CLI::Range(0, 232));
  auto* deployment = cmd->add_option("--deployment", dist.deployment,
                                     "a run over hosts: this is the file's orchestrator host; the others run "
                                     "`landsim host` (docs/deployment.md)")
                         ->check(CLI::ExistingFile);
  cmd->add_flag("--quiet", dist.quiet, "no progress lines");
  distributed_only.push_back(cmd->add_option("--checkpoint-every", dist.checkpoint_every,
                                             "write every service's state each T s of simulated time (landsim resume)")
                                 ->check(CLI::PositiveNumber));
  auto* restart = cmd->add_option("--restart-failed", dist.restart_failed,
                                  "restart every service from the last checkpoint when one dies, at most N times")
                      ->check(CLI::NonNegativeNumber);
  auto* secure = cmd->add_option("--secure", dist.secure,
                                 "DDS Security: every participant with its role's certificate of this folder, made "
                                 "by deploy/make-certificates (docs/security.md)")
                     ->check(CLI::ExistingDirectory);
  distributed_only.push_back(cmd->add_option("--replay", dist.replay,
                                             "SERVICE=RUN_DIR: that run's recording stands in for the service's "
                                             "output (the ship; docs/recording.md)"));
  auto* ros2 = cmd->add_flag("--ros2", o.ros2, "ROS 2 names on DDS: rt/landsim/vehicle_state, "
                                               "landsim::msg::dds_::VehicleState_ (docs/topic-contract.md)");
  ros2->excludes(secure);
  distributed_only.push_back(ros2);
  auto* types = cmd->add_flag("--type-information", o.type_information,
                              "discovery carries each topic's TypeInformation and every process answers "
                              "TypeLookup requests, for Fast DDS dynamic-type tools; other vendors' "
                              "participants (Cyclone DDS) then see none of the run's topics "
                              "(docs/topic-contract.md \"Types at run time\")");
  types->excludes(ros2);
  types->excludes(secure);
  distributed_only.push_back(types);
  distributed_only.insert(distributed_only.end(), {attach, without, domain, deployment, restart, secure});
  for (CLI::Option* option : distributed_only) option->excludes(in_process);
  attach->needs(domain);
  // A deployment places every service itself (and its hosts' services run without DDS Security: docs/deployment.md).
  for (CLI::Option* option : {attach, without, secure}) deployment->excludes(option);
  // --restart-failed restarts the services it started.
  for (CLI::Option* option : {attach, without, deployment}) restart->excludes(option);
}

int run_in_process(const sim::Scenario& s, const std::string& out, const std::vector<std::string>& manifest_lines) {
  std::filesystem::create_directories(out);
  write_manifest(out, s, "in-process", manifest_lines);
  std::map<int, std::unique_ptr<sim::BackgroundCsvWriter>> csv;  // formatted on threads while the frames fly
  for (const auto& v : s.vehicles)
    csv[v.id] = std::make_unique<sim::BackgroundCsvWriter>(out + "/vehicle_" + std::to_string(v.id) + ".csv");

  const auto start = std::chrono::steady_clock::now();
  double next_report = 0;
  const auto sink = [&](const sim::Sample& sample) {
    csv.at(sample.vehicle)->write(sample);
    if (sample.vehicle == s.vehicles.front().id && sample.t >= next_report) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      spdlog::info("t = {:7.2f} s of {:.0f} s  real-time factor {:.0f}x", sample.t, s.end_time,
                   wall > 0 ? sample.t / wall : 0.0);
      next_report += s.end_time / 10.0;
    }
  };
  const sim::RunResult r = sim::run_in_process(s, sink, sim::desired_trajectory_solver(s), sim::regulator_solver(s));
  for (auto& [id, w] : csv) w->close();  // every row on the disk (checked) before the summary
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  struct rusage self {};
  getrusage(RUSAGE_SELF, &self);
  write_summary(out, s, r, wall, {process_usage("landsim", self)});
  std::cout << "run " << s.file << " -> " << out << " (in-process)\n" << summary_table(s, r);
  return r.diverged() ? 3 : 0;
}

// The run flies its folder's concrete scenario (the file with the overrides applied): `landsim run` it to fly it
// again. Its manifest names the overrides.
sim::Scenario concrete_scenario(const RunOptions& o, const std::vector<sim::Override>& overrides, const std::string& out,
                                std::vector<std::string>& manifest_lines) {
  std::filesystem::create_directories(out);
  const std::string concrete = out + "/scenario.yaml";
  std::string all;
  for (const auto& a : o.sets) all += (all.empty() ? "" : " ") + a;
  sim::write_atomically(concrete, "# " + o.scenario + " with --set " + all + "\n" + sim::apply_overrides(o.scenario, overrides));
  for (const auto& a : o.sets) manifest_lines.push_back("set " + a);
  return sim::load_scenario(concrete);
}

}  // namespace

CLI::App* add_run_command(CLI::App& app, RunOptions& o) {
  auto* cmd = app.add_subcommand("run", "run a scenario and write a run folder");
  cmd->add_option("scenario", o.scenario, "scenario YAML")->required();
  cmd->add_option("--out", o.out, "run folder (default runs/<scenario name>)");
  cmd->add_option("--set", o.sets, "key=value: an override of the scenario's YAML, e.g. atmosphere.wind.speed=\"7 m/s\" "
                                   "(docs/scenario-file.md \"Overrides\")");
  cmd->add_flag("--force", o.force, "run into a folder that holds another run, removing that run's files first");
  auto* in_process = cmd->add_flag("--in-process", o.in_process, "run every model in this process (no DDS)");
  add_distributed_options(cmd, in_process, o);
  return cmd;
}

int run(const RunOptions& o) {
  std::vector<sim::Override> overrides;
  for (const auto& a : o.sets) overrides.push_back(sim::parse_override(a));
  sim::Scenario s = sim::load_scenario(o.scenario, overrides);  // everything checked before anything starts
  const std::string out = o.out.empty() ? "runs/" + std::filesystem::path(o.scenario).stem().string() : o.out;
  DistributedOptions dist = o.distributed;
  const auto& w = dist.without;  // the recorder started elsewhere has written its CSV files already
  const bool recorder_elsewhere =
      !o.in_process && (dist.attach || std::find(w.begin(), w.end(), "recorder") != w.end());
  if (!o.in_process) runtime().check_capacity(s, dist);  // before the folder is touched (issue 37)
  prepare_run_folder(out, o.force, recorder_elsewhere);
  std::vector<std::string> manifest_lines;
  if (!overrides.empty()) s = concrete_scenario(o, overrides, out, manifest_lines);
  if (o.in_process) return run_in_process(s, out, manifest_lines);
  if (o.ros2) setenv("LANDSIM_DDS_NAMING", "ros2", 1);  // this process's participant and every service's it starts
  if (o.type_information) setenv("LANDSIM_DDS_TYPE_INFORMATION", "1", 1);  // the same
  dist.out = out;
  return runtime().run_distributed(s, dist);
}

}  // namespace landsim::orchestrator
