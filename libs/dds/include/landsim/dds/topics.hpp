#pragma once
// The topics of a run (DESIGN "Processes and data flow"): each generated IDL type, its topic name, its
// PubSubType and its QoS profile in deploy/dds/landsim.xml.
#include "eventsPubSubTypes.h"
#include "runPubSubTypes.h"
#include "shipPubSubTypes.h"
#include "lockstepPubSubTypes.h"
#include "optimizationPubSubTypes.h"
#include "vehiclePubSubTypes.h"
#include "worldPubSubTypes.h"

namespace landsim::dds {

template <class T>
struct Topic;

#define LANDSIM_TOPIC(Type, topic_name, profile_name)        \
  template <>                                                \
  struct Topic<landsim::msg::Type> {                              \
    using PubSub = landsim::msg::Type##PubSubType;                \
    static constexpr const char* name = topic_name;          \
    static constexpr const char* profile = profile_name;     \
  }

LANDSIM_TOPIC(StepGrant, "landsim/step_grant", "config");
LANDSIM_TOPIC(VehicleState, "landsim/vehicle_state", "step");
LANDSIM_TOPIC(Controls, "landsim/controls", "step");
LANDSIM_TOPIC(VehicleEnd, "landsim/vehicle_end", "config");
LANDSIM_TOPIC(AirData, "landsim/air_data", "step");
LANDSIM_TOPIC(ShipState, "landsim/ship_state", "step");
LANDSIM_TOPIC(Event, "landsim/event", "config");
LANDSIM_TOPIC(RunConfig, "landsim/run_config", "config");
LANDSIM_TOPIC(Summary, "landsim/summary", "config");
LANDSIM_TOPIC(OptimizationRequest, "landsim/optimization_request", "request");
LANDSIM_TOPIC(OptimizationReply, "landsim/optimization_reply", "request");
LANDSIM_TOPIC(ServiceLog, "landsim/service_log", "log");

#undef LANDSIM_TOPIC

}  // namespace landsim::dds
