#pragma once
// What the topology needs to know of a writer or a reader (readiness.hpp): its topic, its direction and how many
// endpoints at the other end it has matched. Every Writer and Reader of a participant is one (endpoints.hpp).
#include "landsim/dds/topology.hpp"

namespace landsim::dds {

class Endpoint {
 public:
  virtual ~Endpoint() = default;
  virtual const char* topic() const = 0;       // the DDS topic name, "landsim/vehicle_state"
  virtual Direction direction() const = 0;
  virtual int matched() const = 0;             // endpoints at the other end, now
};

}  // namespace landsim::dds
