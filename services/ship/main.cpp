// landsim-ship (SPEC §4): the ship's state at every granted step.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "service_scenario.hpp"

using namespace landsim;

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "ship");
  const sim::Scenario scenario = sim::load_scenario(options.scenario);
  if (!scenario.ship) throw std::runtime_error("the scenario has no ship");
  landsim::dds::Service service(options);
  landsim::dds::Writer<landsim::msg::ShipState> writer(service.participant());
  // recorder, autopilot and, with a pilot, the pilot: each must have matched before step 0 is written (volatile)
  const int pilots = std::any_of(scenario.vehicles.begin(), scenario.vehicles.end(), [](const auto& v) { return v.pilot.has_value(); });
  service.announce_ready([&] { return writer.matched() >= 2 + pilots; });

  const long last = std::lround(scenario.end_time / scenario.frame);
  for (long k = 0; k <= last; ++k) {
    if (!service.wait([&] { return service.granted() >= k; })) break;
    const double t = static_cast<double>(k) * scenario.frame;
    auto m = services::ship_message(k, ship::ship_state(*scenario.ship, t));
    writer.write(m);
  }
  service.wait([] { return false; });  // stay until the run stops: the samples must be acknowledged
  return 0;
} catch (const std::exception& e) {
  spdlog::error("landsim-ship: {}", e.what());
  return 1;
}
