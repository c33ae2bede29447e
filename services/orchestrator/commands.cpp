// Every command of `landsim`, in the order of its help (commands.hpp): a command's line here says what it does with
// its options; those whose work needs DDS call the runtime module (runtime_module.hpp), loaded on first use.
#include "commands.hpp"

#include "campaign_command.hpp"
#include "design_report.hpp"
#include "flare_zone_report.hpp"
#include "offline_commands.hpp"
#include "python_command.hpp"
#include "run_command.hpp"
#include "run_registry.hpp"
#include "runtime_module.hpp"
#include "takeover_report.hpp"
#include "trim_report.hpp"

namespace landsim::orchestrator {

void add_every_command(Commands& c) {
  c.add<ValidateOptions>(add_validate_command, validate);
  c.add<RunOptions>(add_run_command, run);
  c.add<AircraftAtTrim>(add_trim_command, [](const AircraftAtTrim& o) {
    return trim_report(o.aircraft, o.config, o.airspeed, o.flight_path, o.height, o.csv);
  });
  c.add<AircraftAtTrim>(add_design_command, [](const AircraftAtTrim& o) {
    return design_report(o.aircraft, o.config, o.airspeed, o.height, o.csv);
  });
  c.add<FlareZoneOptions>(add_flare_zone_command, [](const FlareZoneOptions& o) {
    return flare_zone_report(o.scenario, o.chart_csv, o.chart_points, o.vehicle);
  });
  c.add<TakeoverOptions>(add_takeover_command, [](const TakeoverOptions& o) {
    return takeover_report(o.scenario, o.csv, o.window);
  });
  c.add<ResumeOptions>(add_resume_command, [](const ResumeOptions& o) { return runtime().resume(o); });
  c.add<OptimizeOptions>(add_optimize_command, [](const OptimizeOptions& o) { return runtime().optimize(o); });
  c.add<CampaignOptions>(add_campaign_command, campaign);
  c.add<SecurityPermissionsOptions>(add_security_permissions_command,
                                    [](const SecurityPermissionsOptions& o) { return runtime().security_permissions(o); });
  c.add<HostOptions>(add_host_command, [](const HostOptions& o) { return runtime().host(o); });
  c.add<NoOptions>(add_runs_command, [](const NoOptions&) { return list_runs(); });
  c.add<FolderOptions>(add_report_command, [](const FolderOptions& o) {
    return run_python({"-m", "landsim", "report", o.run}) == 0 ? 0 : 1;
  });
  c.add<FolderOptions>(add_bag_command, [](const FolderOptions& o) {
    return run_python({"-m", "landsim", "bag", o.run, o.out}) == 0 ? 0 : 1;
  });
  c.add<TopicsOptions>(add_topics_command, [](const TopicsOptions& o) { return runtime().topics(o); });
  c.add<EchoOptions>(add_echo_command, [](const EchoOptions& o) { return runtime().echo(o); });
  c.add<ReplayOptions>(add_replay_command, [](const ReplayOptions& o) { return runtime().replay(o); });
}

}  // namespace landsim::orchestrator
