// landsim-recorder (docs/architecture.md "Runs"): records the run into its folder (recorder.hpp) until the run stops;
// a write that fails stops the run naming the file.
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

#include "landsim/sim/output_file.hpp"
#include "landsim/sim/scenario.hpp"
#include "recorder.hpp"

using namespace landsim;

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "recorder");
  if (options.out.empty()) throw std::runtime_error("--out is required");
  // A summary means a finished run (docs/runtime.md "The run folder"): never new frames beside an old one's.
  if (std::filesystem::exists(options.out + "/summary.json"))
    throw std::runtime_error("the run folder '" + options.out + "' holds a finished run (summary.json): give another " +
                             "--out, or remove that run's files (landsim run --force does)");
  const sim::Scenario s = sim::load_scenario(options.scenario);
  // A recorder started by hand may come before the orchestrator that makes the folder.
  std::filesystem::create_directories(options.out);
  landsim::dds::Service service(options);
  try {
    return services::Recorder(service, s, options.out).run();
  } catch (const sim::WriteError& e) {
    // Issue 12: the run stops naming the file. The event reaches the orchestrator (which prints it) even when the
    // log, on the same full disk, cannot be written.
    spdlog::error("landsim-recorder: {}", e.what());
    service.event(0, -1, 0.0, "write_failed", e.what());
    service.events_reach_orchestrator(std::chrono::seconds(5));
    return 1;
  }
} catch (const std::exception& e) {
  spdlog::error("landsim-recorder: {}", e.what());
  return 1;
}
