#pragma once
// One vehicle's control source in a control process (landsim-autopilot, landsim-pilot: control_service.hpp) and the
// inputs it waits for, joined by step.
#include <functional>
#include <string>
#include <vector>

#include "landsim/dds/step_join.hpp"
#include "landsim/sim/arbiter.hpp"
#include "landsim/sim/control_inputs.hpp"
#include "service_scenario.hpp"

namespace landsim::services {

// Its controls of step k, the autoland's mode after them ("" none) and what happened on the way (events of that
// step: kind, t, text), which the loop publishes.
struct SourceEvent {
  std::string kind;
  double t;
  std::string text;
};
struct SourceStep {
  Controls u;
  std::string mode;
  std::vector<SourceEvent> events;
};
using VehicleSource = std::function<SourceStep(const sim::ControlInputs&)>;

// Whether a control source answers a vehicle's states: the autopilot every vehicle's, the pilot those with a pilot.
inline bool serves(sim::ControlRole source, const sim::Vehicle& v) {
  return source == sim::ControlRole::kAutopilot || v.pilot.has_value();
}

struct SourceChannel {
  const sim::Vehicle* v;
  VehicleSource source;
  long next = 0;  // the step whose controls come next
  bool done = false;  // its touchdown state came, or its last step was answered
  landsim::dds::StepJoin<landsim::msg::VehicleState, landsim::msg::AirData> inputs;
};

}  // namespace landsim::services
