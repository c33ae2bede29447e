#pragma once
// The in-process runner (docs/architecture.md "Time: lockstep"): per frame k and vehicle i, the atmosphere gives the
// air data at the vehicle, the control source gives u(i, k), the plant integrates to k+1 — the same step functions, in
// the same order, that the distributed services call, so both give the same bits.
#include <string>
#include <vector>

#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/sim/automatic_controls.hpp"
#include "landsim/sim/pilot_regulator.hpp"
#include "landsim/sim/scenario.hpp"
#include "landsim/sim/vehicle_result.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

// Runs every vehicle to its end; every output_every-th frame and each vehicle's final one go to the sink. An
// anthropocentric vehicle's desired trajectory comes from `desired` (sim::solve_desired_trajectory).
RunResult run_in_process(const Scenario& scenario, const SampleSink& sink, const DesiredTrajectorySolver& desired = {},
                         const RegulatorSolver& regulator = {});

}  // namespace landsim::sim
