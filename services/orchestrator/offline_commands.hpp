#pragma once
// The commands that fly nothing over DDS and write no run (docs/architecture.md "Commands"): a scenario checked, an
// aircraft trimmed, the autopilot's loops designed, the pilot's flare-height zones, the takeover study; the runs alive
// on this host; a run folder's report and its ROS 2 bag.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace landsim::orchestrator {

struct ValidateOptions {
  std::string scenario;
};
CLI::App* add_validate_command(CLI::App& app, ValidateOptions& o);
int validate(const ValidateOptions& o);

struct AircraftAtTrim {  // trim and design: an aircraft, its configuration and the trim point
  std::string aircraft, config = "approach_flaps20";
  double airspeed = 85.07, flight_path = 0, height = 0;
  std::string csv;  // trim: the modes' eigenvalues; design: the loops' step responses
};
CLI::App* add_trim_command(CLI::App& app, AircraftAtTrim& o);
CLI::App* add_design_command(CLI::App& app, AircraftAtTrim& o);

struct FlareZoneOptions {
  std::string scenario, chart_csv;
  int chart_points = 8;
  std::optional<int> vehicle;
};
CLI::App* add_flare_zone_command(CLI::App& app, FlareZoneOptions& o);

struct TakeoverOptions {
  std::string scenario, csv;
  double window = 10;
};
CLI::App* add_takeover_command(CLI::App& app, TakeoverOptions& o);

struct NoOptions {};
CLI::App* add_runs_command(CLI::App& app, NoOptions& o);

struct FolderOptions {  // report and bag: a run folder, and for a bag the folder to write
  std::string run, out;
};
CLI::App* add_report_command(CLI::App& app, FolderOptions& o);
CLI::App* add_bag_command(CLI::App& app, FolderOptions& o);

}  // namespace landsim::orchestrator
