#pragma once
// Service start-up shared by the processes: the scenario (already validated by `landsim`) and its run's topology,
// the vehicles this process serves, and the conversion of topic samples to the libraries' types.
#include <sstream>
#include <vector>

#include "landsim/dds/service.hpp"
#include "landsim/sim/runner.hpp"
#include "landsim/sim/scenario.hpp"
#include "landsim/sim/vehicle_step.hpp"
#include "run_topology.hpp"
#include "vehicle.h"
#include "world.h"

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

inline State state_of(const landsim::msg::VehicleState& m) {
  State x;
  for (int i = 0; i < kStateSize; ++i) x[i] = m.x()[i];
  return x;
}

inline atmosphere::AirData air_of(const landsim::msg::AirData& m) {
  return {Eigen::Vector3d(m.wind()[0], m.wind()[1], m.wind()[2]), m.density()};
}

inline Controls controls_of(const landsim::msg::Controls& m) {
  Controls u;
  for (int i = 0; i < kControlSize; ++i) u[i] = m.u()[i];
  return u;
}

}  // namespace landsim::services
