#pragma once
// Issue 17, docs/specification.md §11–§13: the plan of the pilot who takes over during the glideslope capture — his §11
// optimal controls, re-solved from the state of the takeover (sim::pilot_regulator_plan; in a distributed run
// landsim-trajopt's `pilot_regulator`, docs/trajopt.md), piecewise linear between nodes t_k = k·tf/N after the
// takeover's time.
#include <vector>

#include "landsim/core/state.hpp"

namespace landsim::pilot {

struct RegulatorPlan {
  double start = 0;             // s, the run's time of the takeover
  double tf = 0;                // s, its horizon
  std::vector<Controls> nodes;  // N + 1
  bool converged = false;       // the gradient method's status (he flies his best plan either way)

  bool covers(double t) const { return t >= start && t - start <= tf; }
  Controls at(double t) const;  // held at the ends; std::logic_error without tf > 0 and two nodes
};

}  // namespace landsim::pilot
