// landsim-plant (docs/specification.md §1, docs/architecture.md "Processes and data flow" steps 1 and 4): flies its
// vehicles (plant_service.hpp) until the run stops.
#include <spdlog/spdlog.h>

#include "plant_service.hpp"

using namespace landsim;

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "plant");
  const sim::Scenario s = sim::load_scenario(options.scenario);
  landsim::dds::Service service(options);
  return services::PlantService(service, s, options.vehicles).run();
} catch (const std::exception& e) {
  spdlog::error("landsim-plant: {}", e.what());
  return 1;
}
