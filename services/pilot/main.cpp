// landsim-pilot (DESIGN data flow step 3, SPEC §9, §13): the modelled pilot of every vehicle that has one. He always
// publishes what he would do (Controls with source "pilot"); he flies when the plant's arbitration engages him, and
// takes the controls over from those flown the first step he does.
#include <memory>

#include "control_service.hpp"
#include "landsim/sim/pilot_controls.hpp"

using namespace landsim;

int main(int argc, char** argv) {
  services::ControlRole role;
  role.role = sim::ControlRole::kPilot;
  role.serves = [](const sim::Vehicle& v) { return services::serves(sim::ControlRole::kPilot, v); };
  role.source = [](const sim::Scenario& s, const sim::Vehicle& v, landsim::dds::Service&) {
    auto pilot = std::make_shared<sim::PilotControls>(s, v);
    return [pilot](const sim::ControlInputs& in) { return services::SourceStep{pilot->step(in), "", {}}; };
  };
  return services::run_control_service(argc, argv, role);
}
