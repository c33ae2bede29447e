// landsim-autopilot (docs/architecture.md "Processes and data flow" step 3): every vehicle's automatic controls — open
// loop, holds, the autoland of docs/specification.md §5–§7, the ship approach of §14, the deck landing — engaged while
// the plant's arbitration says so; the autoland's mode on each Controls (a takeover's trigger) and its changes as
// events. An anthropocentric autoland's desired trajectory (docs/specification.md §13) is landsim-trajopt's answer,
// asked once: on a runway before the run, over a deck at step 0, in the air over the deck that the ship's state gives.
#include <algorithm>
#include <map>
#include <memory>

#include "control_service.hpp"
#include "desired_trajectory_client.hpp"
#include "landsim/sim/automatic_controls.hpp"

using namespace landsim;

namespace {

constexpr std::chrono::seconds kTrajoptTimeout{180};  // a runway capture is ≈ 5 s of trajopt's CPU, more under load

}  // namespace

int main(int argc, char** argv) {
  services::ControlRole role;
  role.role = sim::ControlRole::kAutopilot;
  role.serves = [](const sim::Vehicle& v) { return services::serves(sim::ControlRole::kAutopilot, v); };
  // Over a deck, the desired trajectory is asked for at step 0 (from the ship's state then): the step waits.
  role.waits = [](const sim::Vehicle& v) { return v.anthropocentric && v.lands_on_deck(); };
  // One client of trajopt for the process when the run has an anthropocentric vehicle (whichever vehicles this process
  // serves: the endpoints are in the run's topology), created before the process is ready and owned by the vehicles'
  // sources (they go before the participant).
  std::weak_ptr<trajopt::OptimizationClient> shared_client;
  // The runway vehicles' desired trajectories, all asked for when the client is made and awaited one by one as each
  // vehicle's source is made: trajopt's workers solve them side by side.
  std::map<int, trajopt::PendingTrajectory> asked;
  role.source = [&shared_client, &asked, serves = role.serves](const sim::Scenario& s, const sim::Vehicle& v,
                                                               landsim::dds::Service& service) {
    std::shared_ptr<trajopt::OptimizationClient> client = shared_client.lock();
    const bool run_asks = std::any_of(s.vehicles.begin(), s.vehicles.end(), [](const auto& w) { return w.anthropocentric; });
    const auto on_runway = [&](const sim::Vehicle& w) { return serves(w) && w.anthropocentric && !w.lands_on_deck(); };
    if (run_asks && !client) {  // the run's topology gives every autopilot trajopt's endpoints
      client = std::make_shared<trajopt::OptimizationClient>(service.participant(),
                                                             trajopt::requester_name(service.participant()));
      shared_client = client;
      for (const sim::Vehicle* w : services::served_vehicles(s, service.options().vehicles))
        if (on_runway(*w)) {
          spdlog::info("landsim-autopilot: asking landsim-trajopt for {}'s desired trajectory", w->name);
          asked[w->id] = trajopt::send_desired_trajectory_request(*client, w->id, w->nominal_wind, kTrajoptTimeout);
        }
    }
    const auto ask = [client](const sim::Vehicle& flown) {
      spdlog::info("landsim-autopilot: asking landsim-trajopt for {}'s desired trajectory", flown.name);
      return trajopt::request_desired_trajectory(*client, flown.id, flown.nominal_wind, kTrajoptTimeout);
    };
    std::optional<control::DesiredTrajectory> solved;
    if (on_runway(v)) {
      const auto it = asked.find(v.id);
      solved = it != asked.end() ? trajopt::await_desired_trajectory(*client, it->second) : ask(v);
      if (it != asked.end()) asked.erase(it);
    }
    auto automatic = std::make_shared<sim::AutomaticControls>(
        s, v, [ask, solved](const sim::Vehicle& flown) { return solved ? *solved : ask(flown); });
    return [automatic](const sim::ControlInputs& in) {
      services::SourceStep out{automatic->step(in), "", {}};
      for (const auto& change : automatic->take_mode_changes())
        out.events.push_back({"mode", change.t,
                              std::string(control::to_string(change.from)) + " -> " + control::to_string(change.to)});
      if (const auto mode = automatic->mode()) out.mode = control::to_string(*mode);
      return out;
    };
  };
  return services::run_control_service(argc, argv, role);
}
