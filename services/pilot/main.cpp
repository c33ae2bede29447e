// landsim-pilot (docs/architecture.md "Processes and data flow" step 3, docs/specification.md §9, §13): the modelled
// pilot of every vehicle that has one. He always publishes what he would do (Controls with source "pilot"); he flies
// when the plant's arbitration engages him, and takes the controls over from those flown the first step he does. A
// pilot with `capture: regulator` who takes over during the capture flies the §11 regulator's plan (issue 17), which
// landsim-trajopt solves from the state of that step: the step waits for it.
#include <algorithm>
#include <memory>

#include "control_service.hpp"
#include "desired_trajectory_client.hpp"
#include "landsim/sim/pilot_controls.hpp"

using namespace landsim;

namespace {

constexpr std::chrono::seconds kTrajoptTimeout{60};  // one §11 solution: a fraction of a second, more under load

bool flies_regulator(const sim::Vehicle& v) { return v.pilot && v.pilot->capture_regulator; }

}  // namespace

int main(int argc, char** argv) {
  services::ControlRole role;
  role.role = sim::ControlRole::kPilot;
  role.serves = [](const sim::Vehicle& v) { return services::serves(sim::ControlRole::kPilot, v); };
  role.waits = flies_regulator;
  // One client of trajopt for the process when some pilot of the run flies the regulator (the run's topology gives
  // every pilot trajopt's endpoints), made before the process is ready and owned by the vehicles' sources.
  std::weak_ptr<trajopt::OptimizationClient> shared_client;
  role.source = [&shared_client](const sim::Scenario& s, const sim::Vehicle& v, landsim::dds::Service& service) {
    std::shared_ptr<trajopt::OptimizationClient> client = shared_client.lock();
    if (!client && std::any_of(s.vehicles.begin(), s.vehicles.end(), flies_regulator)) {
      client = std::make_shared<trajopt::OptimizationClient>(service.participant(),
                                                             trajopt::requester_name(service.participant()));
      shared_client = client;
    }
    sim::RegulatorSolver regulator;
    if (client)
      regulator = [client](const sim::Vehicle& flown, const State& x, double t) {
        spdlog::info("landsim-pilot: asking landsim-trajopt for {}'s regulator plan at t = {} s", flown.name, t);
        return trajopt::request_regulator_plan(*client, flown.id, x, t, kTrajoptTimeout);
      };
    auto pilot = std::make_shared<sim::PilotControls>(s, v, regulator);
    return [pilot, client](const sim::ControlInputs& in) { return services::SourceStep{pilot->step(in), "", {}}; };
  };
  return services::run_control_service(argc, argv, role);
}
