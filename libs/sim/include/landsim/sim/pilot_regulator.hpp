#pragma once
// Issue 17: who solves the §11 regulator's plan (pilot::RegulatorPlan) of a pilot taking over during the capture —
// in process the library (sim::regulator_solver, desired_trajectory.hpp), in a distributed run landsim-trajopt
// (services/trajopt/regulator_client.hpp): the same plan bit for bit.
#include <functional>

#include "landsim/pilot/regulator_plan.hpp"

namespace landsim::sim {

struct Vehicle;

// The vehicle's pilot's plan from its state x at the run's time t.
using RegulatorSolver = std::function<pilot::RegulatorPlan(const Vehicle&, const State& x, double t)>;

}  // namespace landsim::sim
