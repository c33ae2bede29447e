#pragma once
// The loop of a control source's process (DESIGN data flow step 3), shared by landsim-autopilot and landsim-pilot:
// Controls(i, k) from VehicleState(i, k) and AirData(i, k) with the vehicle's sim::ControlSource — the same step
// function the in-process runner calls, so both services know at which step the pilot takes over (SPEC §13). Each
// publishes its own part (`Role::publish`): the autopilot its controls, engaged until the takeover; the pilot what he
// would do at every step, engaged from the takeover on.
#include <spdlog/spdlog.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "service_scenario.hpp"

namespace landsim::services {

struct ControlRole {
  std::string name;  // the service, and the Controls' source
  std::function<bool(const sim::Vehicle&)> serves;
  // This step's published controls and whether they are engaged, from the stepped source.
  std::function<std::pair<Controls, bool>(const sim::ControlSource&)> publish;
  // Events of this step (mode changes, the takeover), from the stepped source.
  std::function<void(sim::ControlSource&, landsim::dds::Service&, unsigned, long, double)> events;
};

inline int run_control_service(int argc, char** argv, const ControlRole& role) try {
  struct Channel {
    std::unique_ptr<sim::ControlSource> source;
    long next = 0;  // the step whose controls come next
    std::map<long, landsim::msg::VehicleState> states;
    std::map<long, landsim::msg::AirData> air;
    bool ready() const { return states.count(next) && air.count(next); }
  };
  const auto options = landsim::dds::parse_service_options(argc, argv, role.name);
  const sim::Scenario scenario = sim::load_scenario(options.scenario);
  landsim::dds::Service service(options);
  landsim::dds::Reader<landsim::msg::VehicleState> states(service.participant());
  landsim::dds::Reader<landsim::msg::AirData> air(service.participant());
  landsim::dds::Writer<landsim::msg::Controls> controls(service.participant());
  std::map<unsigned, Channel> channels;
  for (const sim::Vehicle* v : served_vehicles(scenario, options.vehicles))
    if (role.serves(*v)) channels[static_cast<unsigned>(v->id)].source = std::make_unique<sim::ControlSource>(scenario, *v);
  service.announce_ready(run_topology(scenario));

  const auto sort_in = [&] {
    for (auto& s : states.pending())
      if (auto it = channels.find(s.vehicle()); it != channels.end() && !s.touchdown()) it->second.states[s.step()] = s;
    for (auto& a : air.pending())
      if (auto it = channels.find(a.vehicle()); it != channels.end()) it->second.air[a.step()] = a;
    states.pending().clear();
    air.pending().clear();
    for (auto& [id, c] : channels)
      if (c.ready()) return true;
    return false;
  };
  while (service.wait(sort_in)) {
    for (auto& [id, c] : channels) {
      while (true) {
        landsim::msg::VehicleState s;
        landsim::msg::AirData a;
        {
          std::lock_guard<std::mutex> lock(service.participant().mutex());
          if (!c.ready()) break;
          s = c.states.at(c.next);
          a = c.air.at(c.next);
          c.states.erase(c.next);
          c.air.erase(c.next);
        }
        c.source->step(s.t(), state_of(s), air_of(a));
        const auto [u, engaged] = role.publish(*c.source);
        landsim::msg::Controls m;
        m.vehicle(id);
        m.step(s.step());
        m.t(s.t());
        m.u({u[0], u[1], u[2], u[3]});
        m.source(role.name);
        m.engaged(engaged);
        controls.write(m);
        role.events(*c.source, service, id, s.step(), s.t());
        ++c.next;
      }
    }
  }
  return 0;
} catch (const std::exception& e) {
  spdlog::error("landsim-{}: {}", role.name, e.what());
  return 1;
}

}  // namespace landsim::services
