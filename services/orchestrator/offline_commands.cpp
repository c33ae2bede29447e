#include "offline_commands.hpp"

#include <iostream>

#include "landsim/sim/scenario.hpp"

namespace landsim::orchestrator {
namespace {

// The aircraft and its trim point, of trim and design (design trims in level flight: no flight path).
void add_trim_point(CLI::App* cmd, AircraftAtTrim& o, bool flight_path) {
  cmd->add_option("aircraft", o.aircraft, "aircraft YAML")->required();
  cmd->add_option("--config", o.config, "configuration name");
  cmd->add_option("--airspeed", o.airspeed, "true airspeed, m/s");
  if (flight_path) cmd->add_option("--flight-path", o.flight_path, "flight-path angle, deg");
  cmd->add_option("--height", o.height, "height, m");
}

}  // namespace

CLI::App* add_validate_command(CLI::App& app, ValidateOptions& o) {
  auto* cmd = app.add_subcommand("validate", "check a scenario file (and its aircraft file)");
  cmd->add_option("scenario", o.scenario, "scenario YAML")->required();
  return cmd;
}

int validate(const ValidateOptions& o) {
  const sim::Scenario s = sim::load_scenario(o.scenario);
  std::cout << o.scenario << ": valid (" << s.aircraft.name << ", " << s.vehicles.size() << " vehicle"
            << (s.vehicles.size() > 1 ? "s" : "") << ", " << s.end_time << " s at " << s.frame << " s)\n";
  return 0;
}

CLI::App* add_trim_command(CLI::App& app, AircraftAtTrim& o) {
  auto* cmd = app.add_subcommand("trim", "trim an aircraft and print its modes");
  add_trim_point(cmd, o, true);
  cmd->add_option("--modes-csv", o.csv, "write the eigenvalues of both blocks to this CSV");
  return cmd;
}

CLI::App* add_design_command(CLI::App& app, AircraftAtTrim& o) {
  auto* cmd = app.add_subcommand("design", "design the autopilot loops (docs/specification.md §5, §6) for an aircraft at a trim");
  add_trim_point(cmd, o, false);
  cmd->add_option("--responses-csv", o.csv, "write the loops' step responses to this CSV");
  return cmd;
}

CLI::App* add_flare_zone_command(CLI::App& app, FlareZoneOptions& o) {
  auto* cmd = app.add_subcommand("flare-zone", "the pilot's allowable flare-height zones and their optimum (docs/specification.md §10)");
  cmd->add_option("scenario", o.scenario, "scenario YAML whose vehicle 1 has a pilot, trimmed on the glideslope")->required();
  cmd->add_option("--chart-csv", o.chart_csv, "write every law's zone on a K_y grid to this CSV");
  cmd->add_option("--chart-points", o.chart_points, "K_y grid points per law")->check(CLI::Range(2, 100));
  cmd->add_option("--vehicle", o.vehicle, "this vehicle's pilot, trimmed on the glideslope in the nominal air of its landing (a deck's)");
  return cmd;
}

CLI::App* add_takeover_command(CLI::App& app, TakeoverOptions& o) {
  auto* cmd = app.add_subcommand("takeover-study", "pilot takeovers all along the approach (docs/specification.md §13)");
  cmd->add_option("scenario", o.scenario, "scenario YAML: autoland variants, each with a pilot")->required();
  cmd->add_option("--csv", o.csv, "write the table to this CSV");
  cmd->add_option("--window", o.window, "seconds after the takeover over which the transient is measured");
  return cmd;
}

CLI::App* add_runs_command(CLI::App& app, NoOptions&) {
  return app.add_subcommand("runs", "list the distributed runs alive on this host (domain, progress, folder)");
}

CLI::App* add_report_command(CLI::App& app, FolderOptions& o) {
  auto* cmd = app.add_subcommand("report", "write a run folder's report.html with its figures (docs/python.md)");
  cmd->add_option("dir", o.run, "the run folder")->required()->check(CLI::ExistingDirectory);
  return cmd;
}

CLI::App* add_bag_command(CLI::App& app, FolderOptions& o) {
  auto* cmd = app.add_subcommand("bag", "write a run's recording as a ROS 2 bag folder, for ros2 bag info/play "
                                        "(docs/recording.md)");
  cmd->add_option("dir", o.run, "the run folder (its recording.db)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("out", o.out, "the bag folder to write (must not exist)")->required();
  return cmd;
}

}  // namespace landsim::orchestrator
