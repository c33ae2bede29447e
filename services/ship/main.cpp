// landsim-ship (SPEC §4): the ship's state at every granted step.
#include <spdlog/spdlog.h>

#include <cmath>

#include "service_scenario.hpp"
#include "ship.h"

using namespace landsim;

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "ship");
  const sim::Scenario scenario = sim::load_scenario(options.scenario);
  if (!scenario.ship) throw std::runtime_error("the scenario has no ship");
  landsim::dds::Service service(options);
  landsim::dds::Writer<landsim::msg::ShipState> writer(service.participant());
  service.announce_ready(services::run_topology(scenario));

  const long last = std::lround(scenario.end_time / scenario.frame);
  for (long k = 0; k <= last; ++k) {
    if (!service.wait([&] { return service.granted() >= k; })) break;
    const double t = static_cast<double>(k) * scenario.frame;
    const ship::ShipState s = ship::ship_state(*scenario.ship, t);
    landsim::msg::ShipState m;
    m.step(k);
    m.t(t);
    m.touchdown_point({s.touchdown_point.x(), s.touchdown_point.y(), s.touchdown_point.z()});
    m.velocity({s.velocity.x(), s.velocity.y(), s.velocity.z()});
    m.course(s.course);
    m.approach_heading(s.approach_heading);
    writer.write(m);
  }
  service.wait([] { return false; });  // stay until the run stops: the samples must be acknowledged
  return 0;
} catch (const std::exception& e) {
  spdlog::error("landsim-ship: {}", e.what());
  return 1;
}
