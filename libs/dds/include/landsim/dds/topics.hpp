#pragma once
// The topics of a run (docs/architecture.md "Processes and data flow"): each generated IDL type, its topic name, its
// PubSubType and its QoS profile in deploy/dds/landsim.xml.
#include "eventsPubSubTypes.h"
#include "runPubSubTypes.h"
#include "shipPubSubTypes.h"
#include "lockstepPubSubTypes.h"
#include "optimizationPubSubTypes.h"
#include "vehiclePubSubTypes.h"
#include "worldPubSubTypes.h"

#include <cstddef>

namespace landsim::dds {

template <class T>
struct Topic;

// described: discovery carries the type's TypeInformation, and dynamic-type tools can ask for the type
// (docs/topic-contract.md "Types at run time"); not for a type that holds a sequence of structs, whose TypeObject
// Fast DDS 2.9 cannot turn into a dynamic type (it crashes the participant that tries).
#define LANDSIM_TOPIC(Type, topic_name, profile_name, is_described) \
  template <>                                                      \
  struct Topic<landsim::msg::Type> {                               \
    using PubSub = landsim::msg::Type##PubSubType;                 \
    static constexpr const char* name = topic_name;                \
    static constexpr const char* profile = profile_name;           \
    static constexpr bool described = is_described;                \
  }

LANDSIM_TOPIC(StepGrant, "landsim/step_grant", "config", true);
LANDSIM_TOPIC(VehicleState, "landsim/vehicle_state", "step", true);
LANDSIM_TOPIC(Controls, "landsim/controls", "step", true);
LANDSIM_TOPIC(VehicleEnd, "landsim/vehicle_end", "config", true);
LANDSIM_TOPIC(AirData, "landsim/air_data", "step", true);
LANDSIM_TOPIC(ShipState, "landsim/ship_state", "step", true);
LANDSIM_TOPIC(Event, "landsim/event", "config", true);
LANDSIM_TOPIC(RunConfig, "landsim/run_config", "config", true);
LANDSIM_TOPIC(Summary, "landsim/summary", "config", true);
LANDSIM_TOPIC(OptimizationRequest, "landsim/optimization_request", "request", true);
LANDSIM_TOPIC(OptimizationReply, "landsim/optimization_reply", "request", false);  // sequence<ProgramSegment>
LANDSIM_TOPIC(ServiceLog, "landsim/service_log", "log", true);
LANDSIM_TOPIC(VehicleStateBatch, "landsim/vehicle_state_batch", "step", false);
LANDSIM_TOPIC(ControlsBatch, "landsim/controls_batch", "step", false);
LANDSIM_TOPIC(AirDataBatch, "landsim/air_data_batch", "step", false);
LANDSIM_TOPIC(ShipStateBatch, "landsim/ship_state_batch", "step", false);
LANDSIM_TOPIC(Progress, "landsim/progress", "step", false);

#undef LANDSIM_TOPIC

// The lockstep's wire form of a per-vehicle type (issue 14, docs/topic-contract.md "Batches"): one sample a writer
// and turn carrying every vehicle it has; the per-vehicle topic is the consumers' view.
template <class T>
struct BatchOf;
template <>
struct BatchOf<landsim::msg::VehicleState> {
  using type = landsim::msg::VehicleStateBatch;
};
template <>
struct BatchOf<landsim::msg::Controls> {
  using type = landsim::msg::ControlsBatch;
};
template <>
struct BatchOf<landsim::msg::AirData> {
  using type = landsim::msg::AirDataBatch;
};
template <>
struct BatchOf<landsim::msg::ShipState> {
  using type = landsim::msg::ShipStateBatch;
};
constexpr std::size_t kBatchItems = 64;  // the IDL's bound of a batch's sequence

}  // namespace landsim::dds
