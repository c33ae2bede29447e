#pragma once
// Service start-up shared by the processes: the scenario (already validated by `landsim`) and its run's topology,
// the vehicles this process serves; the conversions of topic samples are in messages.hpp.
#include <sstream>
#include <vector>

#include "landsim/dds/service.hpp"
#include "landsim/sim/scenario.hpp"
#include "messages.hpp"
#include "run_topology.hpp"

namespace landsim::services {

// The vehicles of the scenario that --vehicles names (all when empty).
inline std::vector<const sim::Vehicle*> served_vehicles(const sim::Scenario& s, const std::string& ids) {
  std::vector<const sim::Vehicle*> out;
  if (ids.empty()) {
    for (const auto& v : s.vehicles) out.push_back(&v);
    return out;
  }
  std::stringstream in(ids);
  std::string id;
  while (std::getline(in, id, ',')) out.push_back(&s.vehicle(std::stoi(id)));
  return out;
}

}  // namespace landsim::services
