// landsim: the command a user types (docs/architecture.md "Commands"): `run` (distributed over DDS by default, or
// --in-process), `validate`, `trim`, `optimize` (one trajopt request).
#include <CLI/CLI.hpp>
#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "landsim/sim/background_csv_writer.hpp"
#include "landsim/sim/desired_trajectory.hpp"
#include "landsim/sim/input_error.hpp"
#include "landsim/sim/output_file.hpp"
#include "landsim/sim/scenario_overrides.hpp"
#include "landsim/sim/scenario.hpp"
#include "campaign_command.hpp"
#include "design_report.hpp"
#include "flare_zone_report.hpp"
#include "takeover_report.hpp"
#include "trim_report.hpp"
#include "run_folder.hpp"
#include "run_registry.hpp"
#include "runtime_module.hpp"
#include "python_command.hpp"
#include "usage_error.hpp"
#include "landsim_commit.h"

namespace {

using namespace landsim;

int validate(const std::string& file) {
  const sim::Scenario s = sim::load_scenario(file);
  std::cout << file << ": valid (" << s.aircraft.name << ", " << s.vehicles.size() << " vehicle"
            << (s.vehicles.size() > 1 ? "s" : "") << ", " << s.end_time << " s at " << s.frame << " s)\n";
  return 0;
}

int run_in_process(const sim::Scenario& s, const std::string& out, const std::vector<std::string>& manifest_lines) {
  const std::string& file = s.file;
  std::filesystem::create_directories(out);
  orchestrator::write_manifest(out, s, "in-process", manifest_lines);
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
  orchestrator::write_summary(out, s, r, wall, {orchestrator::process_usage("landsim", self)});
  std::cout << "run " << file << " -> " << out << " (in-process)\n" << orchestrator::summary_table(s, r);
  return r.diverged() ? 3 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"landsim: approach and landing simulation (docs/specification.md, docs/architecture.md)"};
  app.require_subcommand(1);
  app.fallthrough();  // --log-level also after the command's own options
  app.set_version_flag("--version", "landsim " LANDSIM_VERSION " (" LANDSIM_COMMIT ")");
  // Results on stdout, logs (progress, warnings) on stderr; SPDLOG_LEVEL or --log-level, which the services inherit.
  spdlog::set_default_logger(spdlog::stderr_color_st("landsim"));
  spdlog::cfg::load_env_levels();
  std::string log_level;
  app.add_option("--log-level", log_level, "what is logged: trace, debug, info (default), warn, error, off; also "
                                           "SPDLOG_LEVEL; the services started inherit it")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  std::string file, out, aircraft, config = "approach_flaps20";
  double airspeed = 85.07, path = 0, height = 0;

  auto* validate_cmd = app.add_subcommand("validate", "check a scenario file (and its aircraft file)");
  validate_cmd->add_option("scenario", file, "scenario YAML")->required();
  auto* run_cmd = app.add_subcommand("run", "run a scenario and write a run folder");
  run_cmd->add_option("scenario", file, "scenario YAML")->required();
  run_cmd->add_option("--out", out, "run folder (default runs/<scenario name>)");
  std::vector<std::string> sets;
  run_cmd->add_option("--set", sets, "key=value: an override of the scenario's YAML, e.g. atmosphere.wind.speed=\"7 m/s\" "
                                     "(docs/scenario-file.md \"Overrides\")");
  bool force = false;
  run_cmd->add_flag("--force", force, "run into a folder that holds another run, removing that run's files first");
  auto* trim_cmd = app.add_subcommand("trim", "trim an aircraft and print its modes");
  trim_cmd->add_option("aircraft", aircraft, "aircraft YAML")->required();
  trim_cmd->add_option("--config", config, "configuration name");
  trim_cmd->add_option("--airspeed", airspeed, "true airspeed, m/s");
  trim_cmd->add_option("--flight-path", path, "flight-path angle, deg");
  trim_cmd->add_option("--height", height, "height, m");
  std::string modes_csv;
  trim_cmd->add_option("--modes-csv", modes_csv, "write the eigenvalues of both blocks to this CSV");
  auto* design_cmd = app.add_subcommand("design", "design the autopilot loops (docs/specification.md §5, §6) for an aircraft at a trim");
  design_cmd->add_option("aircraft", aircraft, "aircraft YAML")->required();
  design_cmd->add_option("--config", config, "configuration name");
  design_cmd->add_option("--airspeed", airspeed, "true airspeed, m/s");
  design_cmd->add_option("--height", height, "height, m");
  std::string responses_csv;
  design_cmd->add_option("--responses-csv", responses_csv, "write the loops' step responses to this CSV");
  auto* zone_cmd = app.add_subcommand("flare-zone", "the pilot's allowable flare-height zones and their optimum (docs/specification.md §10)");
  zone_cmd->add_option("scenario", file, "scenario YAML whose vehicle 1 has a pilot, trimmed on the glideslope")->required();
  std::string chart_csv;
  int chart_points = 8;
  zone_cmd->add_option("--chart-csv", chart_csv, "write every law's zone on a K_y grid to this CSV");
  zone_cmd->add_option("--chart-points", chart_points, "K_y grid points per law")->check(CLI::Range(2, 100));
  std::optional<int> zone_vehicle;
  zone_cmd->add_option("--vehicle", zone_vehicle,
                       "this vehicle's pilot, trimmed on the glideslope in the nominal air of its landing (a deck's)");
  auto* takeover_cmd = app.add_subcommand("takeover-study", "pilot takeovers all along the approach (docs/specification.md §13)");
  takeover_cmd->add_option("scenario", file, "scenario YAML: autoland variants, each with a pilot")->required();
  std::string takeover_csv;
  double window = 10;
  takeover_cmd->add_option("--csv", takeover_csv, "write the table to this CSV");
  takeover_cmd->add_option("--window", window, "seconds after the takeover over which the transient is measured");
  bool in_process = false;
  orchestrator::DistributedOptions dist;
  auto* in_process_opt = run_cmd->add_flag("--in-process", in_process, "run every model in this process (no DDS)");
  // The options of a distributed run: an in-process run has no processes to pace, attach, place or restart.
  std::vector<CLI::Option*> distributed_only{
      run_cmd->add_option("--realtime", dist.realtime, "pace the run at this multiple of real time (0: as fast as possible)")
          ->check(CLI::NonNegativeNumber),
      run_cmd->add_option("--window", dist.window, "lockstep window W, frames")->check(CLI::Range(1, 10000))};
  auto* attach = run_cmd->add_flag("--attach", dist.attach, "spawn no service: attach to ones started on --domain (--without all)");
  auto* without = run_cmd->add_option("--without", dist.without, "services started elsewhere, comma-separated: wait for them")
                      ->delimiter(',');
  distributed_only.push_back(
      run_cmd->add_option("--connect-timeout", dist.connect_timeout, "s to wait for the services started elsewhere")
          ->check(CLI::PositiveNumber));
  auto* domain = run_cmd->add_option("--domain", dist.domain, "DDS domain id (default: a free one)")->check(CLI::Range(0, 232));
  auto* deployment = run_cmd->add_option("--deployment", dist.deployment,
                                         "a run over hosts: this is the file's orchestrator host; the others run "
                                         "`landsim host` (docs/deployment.md)")
                         ->check(CLI::ExistingFile);
  run_cmd->add_flag("--quiet", dist.quiet, "no progress lines");
  distributed_only.push_back(run_cmd->add_option("--checkpoint-every", dist.checkpoint_every,
                                                 "write every service's state each T s of simulated time (landsim resume)")
                                 ->check(CLI::PositiveNumber));
  auto* restart = run_cmd->add_option("--restart-failed", dist.restart_failed,
                                      "restart every service from the last checkpoint when one dies, at most N times")
                      ->check(CLI::NonNegativeNumber);
  orchestrator::ResumeOptions resume_options;
  auto* resume_cmd = orchestrator::add_resume_command(app, resume_options);
  auto* secure = run_cmd->add_option("--secure", dist.secure,
                                     "DDS Security: every participant with its role's certificate of this folder, made "
                                     "by deploy/make-certificates (docs/security.md)")
                     ->check(CLI::ExistingDirectory);
  distributed_only.push_back(run_cmd->add_option("--replay", dist.replay,
                                                 "SERVICE=RUN_DIR: that run's recording stands in for the service's "
                                                 "output (the ship; docs/recording.md)"));
  bool ros2 = false;
  auto* ros2_opt = run_cmd->add_flag("--ros2", ros2, "ROS 2 names on DDS: rt/landsim/vehicle_state, "
                                                      "landsim::msg::dds_::VehicleState_ (docs/topic-contract.md)");
  ros2_opt->excludes(secure);
  distributed_only.push_back(ros2_opt);
  bool type_information = false;
  auto* types_opt = run_cmd->add_flag("--type-information", type_information,
                                      "discovery carries each topic's TypeInformation and every process answers "
                                      "TypeLookup requests, for Fast DDS dynamic-type tools; other vendors' "
                                      "participants (Cyclone DDS) then see none of the run's topics "
                                      "(docs/topic-contract.md \"Types at run time\")");
  types_opt->excludes(ros2_opt);
  types_opt->excludes(secure);
  distributed_only.push_back(types_opt);
  distributed_only.insert(distributed_only.end(), {attach, without, domain, deployment, restart, secure});
  for (CLI::Option* o : distributed_only) o->excludes(in_process_opt);
  attach->needs(domain);
  // A deployment places every service itself (and its hosts' services run without DDS Security: docs/deployment.md).
  for (CLI::Option* o : {attach, without, secure}) deployment->excludes(o);
  // --restart-failed restarts the services it started.
  for (CLI::Option* o : {attach, without, deployment}) restart->excludes(o);
  orchestrator::OptimizeOptions optimize_options;
  auto* optimize_cmd = orchestrator::add_optimize_command(app, optimize_options);
  orchestrator::CampaignOptions campaign_options;
  auto* campaign_cmd = orchestrator::add_campaign_command(app, campaign_options);
  orchestrator::SecurityPermissionsOptions permissions_options;
  auto* permissions_cmd = orchestrator::add_security_permissions_command(app, permissions_options);
  orchestrator::HostOptions host_options;
  auto* host_cmd = orchestrator::add_host_command(app, host_options);
  auto* runs_cmd = app.add_subcommand("runs", "list the distributed runs alive on this host (domain, progress, folder)");
  std::string report_dir;
  auto* report_cmd = app.add_subcommand("report", "write a run folder's report.html with its figures (docs/python.md)");
  report_cmd->add_option("dir", report_dir, "the run folder")->required()->check(CLI::ExistingDirectory);
  std::string bag_run, bag_out;
  auto* bag_cmd = app.add_subcommand("bag", "write a run's recording as a ROS 2 bag folder, for ros2 bag info/play "
                                            "(docs/recording.md)");
  bag_cmd->add_option("dir", bag_run, "the run folder (its recording.db)")->required()->check(CLI::ExistingDirectory);
  bag_cmd->add_option("out", bag_out, "the bag folder to write (must not exist)")->required();
  orchestrator::TopicsOptions topics_options;
  auto* topics_cmd = orchestrator::add_topics_command(app, topics_options);
  orchestrator::EchoOptions echo_options;
  auto* echo_cmd = orchestrator::add_echo_command(app, echo_options);
  orchestrator::ReplayOptions replay_options;
  auto* replay_cmd = orchestrator::add_replay_command(app, replay_options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the message (or the help, or the version)
    return code == 0 ? 0 : 2;      // a bad command line is bad input
  }
  if (!log_level.empty()) {
    spdlog::set_level(spdlog::level::from_str(log_level));
    setenv("SPDLOG_LEVEL", log_level.c_str(), 1);
  }

  try {
    if (*validate_cmd) return validate(file);
    if (*run_cmd) {
      std::vector<sim::Override> overrides;
      for (const auto& a : sets) overrides.push_back(sim::parse_override(a));
      sim::Scenario s = sim::load_scenario(file, overrides);  // everything checked before anything starts
      if (out.empty()) out = "runs/" + std::filesystem::path(file).stem().string();
      const auto& w = dist.without;  // the recorder started elsewhere has written its CSV files already
      const bool recorder_elsewhere =
          !in_process && (dist.attach || std::find(w.begin(), w.end(), "recorder") != w.end());
      if (!in_process) orchestrator::runtime().check_capacity(s, dist);  // before the folder is touched (issue 37)
      orchestrator::prepare_run_folder(out, force, recorder_elsewhere);
      std::vector<std::string> manifest_lines;
      if (!overrides.empty()) {  // the run flies its folder's concrete scenario: `landsim run` it to fly it again
        std::filesystem::create_directories(out);
        const std::string concrete = out + "/scenario.yaml";
        sim::write_atomically(concrete, "# " + file + " with --set " + [&] {
          std::string all;
          for (const auto& a : sets) all += (all.empty() ? "" : " ") + a;
          return all;
        }() + "\n" + sim::apply_overrides(file, overrides));
        s = sim::load_scenario(concrete);
        for (const auto& a : sets) manifest_lines.push_back("set " + a);
      }
      if (in_process) return run_in_process(s, out, manifest_lines);
      if (ros2) setenv("LANDSIM_DDS_NAMING", "ros2", 1);  // this process's participant and every service's it starts
      if (type_information) setenv("LANDSIM_DDS_TYPE_INFORMATION", "1", 1);  // the same
      dist.out = out;
      return orchestrator::runtime().run_distributed(s, dist);
    }
    if (*optimize_cmd) return orchestrator::runtime().optimize(optimize_options);
    if (*campaign_cmd) return orchestrator::campaign(campaign_options);
    if (*resume_cmd) return orchestrator::runtime().resume(resume_options);
    if (*permissions_cmd) return orchestrator::runtime().security_permissions(permissions_options);
    if (*host_cmd) return orchestrator::runtime().host(host_options);
    if (*echo_cmd) return orchestrator::runtime().echo(echo_options);
    if (*runs_cmd) return orchestrator::list_runs();
    if (*report_cmd) return orchestrator::run_python({"-m", "landsim", "report", report_dir}) == 0 ? 0 : 1;
    if (*bag_cmd) return orchestrator::run_python({"-m", "landsim", "bag", bag_run, bag_out}) == 0 ? 0 : 1;
    if (*topics_cmd) return orchestrator::runtime().topics(topics_options);
    if (*replay_cmd) return orchestrator::runtime().replay(replay_options);
    if (*trim_cmd) return orchestrator::trim_report(aircraft, config, airspeed, path, height, modes_csv);
    if (*takeover_cmd) return orchestrator::takeover_report(file, takeover_csv, window);
    if (*zone_cmd) return orchestrator::flare_zone_report(file, chart_csv, chart_points, zone_vehicle);
    if (*design_cmd) return orchestrator::design_report(aircraft, config, airspeed, height, responses_csv);
  } catch (const std::exception& e) {
    std::cerr << "landsim: " << e.what() << "\n";
    // Bad input (a file, a command line) is 2, anything else 1.
    const bool bad_input = dynamic_cast<const sim::InputError*>(&e) || dynamic_cast<const orchestrator::UsageError*>(&e);
    return bad_input ? 2 : 1;
  }
  return 0;
}
