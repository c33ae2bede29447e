#pragma once
// The topology of a scenario's run (libs/dds topology.hpp): a ship service when it has a ship, a pilot service when
// a vehicle has a pilot, landsim-trajopt when a vehicle flies the anthropocentric trajectory.
#include "landsim/dds/topology.hpp"
#include "landsim/sim/scenario.hpp"

namespace landsim::services {

inline landsim::dds::Topology run_topology(const sim::Scenario& s) {
  landsim::dds::RunShape shape;
  shape.ship = s.ship.has_value();
  for (const auto& v : s.vehicles) {
    shape.pilot = shape.pilot || v.pilot.has_value();
    shape.anthropocentric = shape.anthropocentric || v.anthropocentric;
  }
  return landsim::dds::Topology(shape);
}

}  // namespace landsim::services
