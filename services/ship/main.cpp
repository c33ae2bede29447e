// landsim-ship (docs/specification.md §4): the ship's state at every granted step — the model's, or with --replay a
// recorded run's (recorded_ship.hpp).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

#include "checkpoint.hpp"
#include "recorded_ship.hpp"
#include "service_scenario.hpp"

using namespace landsim;

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "ship");
  const sim::Scenario scenario = sim::load_scenario(options.scenario);
  if (!scenario.ship) throw std::runtime_error("the scenario has no ship");
  landsim::dds::Service service(options);
  const std::optional<services::RecordedShip> recorded =
      options.replay.empty() ? std::nullopt : std::optional<services::RecordedShip>(options.replay);
  landsim::dds::BatchWriter<landsim::msg::ShipState> writer(service.participant());
  service.announce_ready(services::run_topology(scenario));

  // A function of time: its state at a checkpoint boundary K is only that it has published every step before K.
  services::Checkpointing checkpoints(service, false);
  const long first = checkpoints.resuming() ? sim::read_plant_checkpoint(checkpoints.plant_file(checkpoints.resume_folder())).boundary : 0;
  const long last = std::lround(scenario.end_time / scenario.frame);
  for (long k = first; k <= last;) {
    if (!checkpoints.wait([&] { return service.granted() >= k; }, [&](long boundary) { return k == boundary; },
                          [&](const std::string& folder, long boundary) { services::write_boundary(checkpoints, folder, boundary); }))
      break;
    long granted;
    {
      std::lock_guard<std::mutex> lock(service.participant().mutex());
      granted = service.granted();
    }
    // Every granted step in this turn: one batch a grant (issue 14), not one sample a step. A grant never passes a
    // checkpoint's boundary before the boundary is written (the wait above writes it when k reaches it).
    for (; k <= std::min(granted, last); ++k) {
      const double t = static_cast<double>(k) * scenario.frame;
      auto m = recorded ? recorded->at(k, t) : services::ship_message(k, ship::ship_state(*scenario.ship, t));
      writer.write(m);
    }
  }
  service.wait([] { return false; });  // stay until the run stops: the samples must be acknowledged
  return service.exit_code();
} catch (const std::exception& e) {
  spdlog::error("landsim-ship: {}", e.what());
  return 1;
}
