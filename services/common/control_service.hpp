#pragma once
// The loop of a control source's process (docs/architecture.md "Processes and data flow" step 3), shared by
// landsim-autopilot and landsim-pilot: Controls(i, k) from VehicleState(i, k) (the state, the controls flown over frame
// k − 1 and the engaged source), AirData(i, k) and, with a ship, ShipState(k) — each from the role that owns it, joined
// by step. Each process computes only its own source's controls; the plant's arbitration says which one flies
// (docs/topic-contract.md).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>

#include "control_checkpoint.hpp"
#include "landsim/dds/step_join.hpp"
#include "landsim/sim/arbiter.hpp"
#include "landsim/sim/control_inputs.hpp"
#include "service_scenario.hpp"

namespace landsim::services {

struct ControlRole {
  sim::ControlRole role;  // its name is the Controls' source and the process's default name
  std::function<bool(const sim::Vehicle&)> serves;
  std::function<VehicleSource(const sim::Scenario&, const sim::Vehicle&, landsim::dds::Service&)> source;
  // Whether the vehicle's source may wait for another process inside a step (the autopilot asking landsim-trajopt
  // over a deck): then the process's turns run on its own thread, never on arrival (Participant::serve).
  std::function<bool(const sim::Vehicle&)> waits = [](const sim::Vehicle&) { return false; };
};

inline int run_control_service(int argc, char** argv, const ControlRole& role) try {
  const std::string name(sim::to_string(role.role));
  const auto options = landsim::dds::parse_service_options(argc, argv, name);
  const sim::Scenario scenario = sim::load_scenario(options.scenario);
  landsim::dds::Service service(options);
  landsim::dds::BatchReader<landsim::msg::VehicleState> states(service.participant());
  landsim::dds::BatchReader<landsim::msg::AirData> air(service.participant());
  landsim::dds::BatchReader<landsim::msg::ShipState> ship(service.participant());
  landsim::dds::BatchWriter<landsim::msg::Controls> controls(service.participant());
  std::map<unsigned, SourceChannel> channels;
  for (const sim::Vehicle* v : served_vehicles(scenario, options.vehicles))
    if (role.serves(*v)) channels[static_cast<unsigned>(v->id)] = {v, role.source(scenario, *v, service), 0, false, {}};
  const long last_step = std::lround(scenario.end_time / scenario.frame);
  std::map<long, landsim::msg::ShipState> ships;  // one ship for every vehicle, by step
  service.announce_ready(run_topology(scenario));
  ControlCheckpoints checkpoints(service, channels);  // with --resume: the sources replayed to the checkpoint

  const auto ready = [&](const SourceChannel& c) { return c.inputs.complete(c.next) && (!scenario.ship || ships.count(c.next)); };
  const auto sort_in = [&] {
    for (auto& s : states.pending())  // step −1 is the plant's trim point, for the atmosphere; no frame follows a touchdown
      if (auto it = channels.find(s.vehicle()); it != channels.end() && s.step() >= 0) {
        if (s.touchdown()) it->second.done = true;
        else it->second.inputs.put(s.step(), s);
      }
    for (auto& a : air.pending())
      if (auto it = channels.find(a.vehicle()); it != channels.end() && a.step() >= 0) it->second.inputs.put(a.step(), a);
    // The ship's states, while a vehicle still flies (after the last one, nothing would prune them)
    const bool flying = std::any_of(channels.begin(), channels.end(), [](const auto& c) { return !c.second.done; });
    for (auto& s : ship.pending())
      if (flying) ships[s.step()] = s;
    states.pending().clear();
    air.pending().clear();
    ship.pending().clear();
    for (auto& [id, c] : channels)
      if (ready(c)) return true;
    return false;
  };
  const bool on_arrival = std::none_of(channels.begin(), channels.end(), [&](const auto& c) { return role.waits(*c.second.v); });
  checkpoints.serve(sort_in, [&] {
    for (auto& [id, c] : channels) {
      while (true) {
        sim::ControlInputs in;
        landsim::msg::VehicleState s;
        {
          std::lock_guard<std::mutex> lock(service.participant().mutex());
          if (!ready(c)) break;
          s = c.inputs.at<landsim::msg::VehicleState>(c.next);
          in.air = air_of(c.inputs.at<landsim::msg::AirData>(c.next));
          if (scenario.ship) in.ship = ship_of(ships.at(c.next));
          c.inputs.erase_before(c.next + 1);
        }
        in.step = s.step();
        in.t = s.t();
        in.x = state_of(s);
        in.flown = flown_of(s);
        in.engaged = s.engaged().to_string() == name;
        checkpoints.consumed(id, in);
        const SourceStep out = c.source(in);
        auto m = controls_message(id, s.step(), s.t(), out.u, name, in.engaged, out.mode);
        controls.write(m);
        for (const auto& e : out.events) service.event(id, in.step, e.t, e.kind, e.text);
        ++c.next;
        c.done = c.done || c.next > last_step;
      }
    }
    std::lock_guard<std::mutex> lock(service.participant().mutex());
    long oldest = std::numeric_limits<long>::max();
    for (auto& [id, c] : channels)  // the ship's states no running vehicle needs any more
      if (!c.done) oldest = std::min(oldest, c.next);
    ships.erase(ships.begin(), ships.lower_bound(oldest));
    return true;
  }, on_arrival);
  return service.exit_code();
} catch (const std::exception& e) {
  spdlog::error("landsim-{}: {}", sim::to_string(role.role), e.what());
  return 1;
}

}  // namespace landsim::services
