// landsim-atmosphere (docs/specification.md §2, docs/architecture.md "Processes and data flow" step 2): the shared
// world's air at every vehicle. For each VehicleState(i, k) it publishes AirData(i, k): the wind field and density at
// that place and time.
#include <spdlog/spdlog.h>

#include "checkpoint.hpp"
#include "service_scenario.hpp"

using namespace landsim;

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "atmosphere");
  const sim::Scenario scenario = sim::load_scenario(options.scenario);
  landsim::dds::Service service(options);
  landsim::dds::BatchReader<landsim::msg::VehicleState> states(service.participant());
  landsim::dds::BatchWriter<landsim::msg::AirData> air(service.participant());
  service.announce_ready(services::run_topology(scenario));
  // A function of place and time (the turbulence too: wind_field.hpp): nothing to keep at a checkpoint.
  services::Checkpointing checkpoints(service, true);
  const auto write_checkpoint = [&](const std::string& folder, long boundary) {
    services::write_boundary(checkpoints, folder, boundary);
  };

  // Each turn on the arrival of the states that make it (Participant::serve: no wake-up of this thread a hop).
  std::deque<landsim::msg::VehicleState> batch;
  checkpoints.serve([&] { return !states.pending().empty(); }, [](long) { return true; }, write_checkpoint, [&] {
    {
      std::lock_guard<std::mutex> lock(service.participant().mutex());
      batch.swap(states.pending());
    }
    for (const auto& s : batch) {
      if (s.touchdown()) continue;  // the run ends there: no frame follows
      // the field at that place and time (step −1: a trim point, at t = 0)
      auto m = services::air_message(s.vehicle(), s.step(), s.t(),
                                     scenario.atmosphere.at(Eigen::Vector3d(s.x()[kXg], s.x()[kYg], s.x()[kZg]), s.t()));
      air.write(m);
    }
    batch.clear();
    return true;
  }, true);
  return service.exit_code();
} catch (const std::exception& e) {
  spdlog::error("landsim-atmosphere: {}", e.what());
  return 1;
}
