#pragma once
// What the topology needs to know of a writer or a reader (readiness.hpp): its topic, its direction and how many
// endpoints at the other end it has matched, and whose. Every Writer and Reader of a participant is one
// (endpoints.hpp).
#include <vector>

#include "landsim/dds/roster.hpp"
#include "landsim/dds/topology.hpp"

namespace landsim::dds {

class Endpoint {
 public:
  virtual ~Endpoint() = default;
  virtual const char* topic() const = 0;       // the DDS topic name, "landsim/vehicle_state"
  virtual Direction direction() const = 0;
  virtual int matched() const = 0;             // endpoints at the other end, now
  // The participants of the endpoints matched at the other end (with the participant's lock held).
  virtual std::vector<ParticipantId> matched_participants() const = 0;
  // The roster has learnt who participant `id` is: a reader takes (or drops) what it kept of its samples.
  virtual void release(const ParticipantId& /*id*/) {}
};

}  // namespace landsim::dds
