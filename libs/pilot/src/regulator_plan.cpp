#include "landsim/pilot/regulator_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace landsim::pilot {

Controls RegulatorPlan::at(double t) const {
  if (nodes.size() < 2 || !(tf > 0)) throw std::logic_error("RegulatorPlan: needs tf > 0 and two nodes or more");
  const double intervals = static_cast<double>(nodes.size() - 1);
  const double s = std::clamp((t - start) / tf * intervals, 0.0, intervals);
  const std::size_t k = std::min(static_cast<std::size_t>(std::floor(s)), nodes.size() - 2);
  const double w = s - static_cast<double>(k);
  return (1.0 - w) * nodes[k] + w * nodes[k + 1];  // as optim::ControlGrid::at, on the plan's own nodes
}

}  // namespace landsim::pilot
