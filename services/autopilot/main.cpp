// landsim-autopilot (DESIGN data flow step 3): every vehicle's automatic controls — open loop, holds, the autoland of
// SPEC §5–§7, the ship approach of §14, the deck landing — engaged while the plant's arbitration says so; the
// autoland's mode on each Controls (a takeover's trigger) and its changes as events.
#include <memory>

#include "control_service.hpp"
#include "landsim/sim/automatic_controls.hpp"
#include "landsim/sim/desired_trajectory.hpp"

using namespace landsim;

int main(int argc, char** argv) {
  services::ControlRole role;
  role.role = sim::ControlRole::kAutopilot;
  role.serves = [](const sim::Vehicle&) { return true; };
  role.source = [](const sim::Scenario& s, const sim::Vehicle& v, landsim::dds::Service& service) {
    // SPEC §13's desired trajectory: on a runway solved here, before the run; over a deck at step 0, in the air
    // the ship's state gives.
    std::optional<sim::DesiredTrajectory> solved;
    if (v.anthropocentric && !v.lands_on_deck()) solved = sim::solve_desired_trajectory(s, v);
    auto automatic = std::make_shared<sim::AutomaticControls>(s, v, [&s, solved](const sim::Vehicle& flown) {
      return solved ? *solved : sim::solve_desired_trajectory(s, flown);
    });
    const auto id = static_cast<unsigned>(v.id);
    return [automatic, &service, id](const sim::ControlInputs& in) {
      services::SourceStep out{automatic->step(in), ""};
      for (const auto& change : automatic->take_mode_changes())
        service.event(id, in.step, change.t, "mode",
                      std::string(control::to_string(change.from)) + " -> " + control::to_string(change.to));
      if (const auto mode = automatic->mode()) out.mode = control::to_string(*mode);
      return out;
    };
  };
  return services::run_control_service(argc, argv, role);
}
