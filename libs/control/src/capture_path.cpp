#include "landsim/control/capture_path.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace landsim::control {

CapturePath::Point CapturePath::at(double xg) const {
  if (x.size() < 2 || height.size() != x.size() || slope.size() != x.size())
    throw std::logic_error("CapturePath: needs at least 2 samples of x, height and slope");
  const auto upper = std::upper_bound(x.begin() + 1, x.end() - 1, xg);
  const std::size_t k = std::distance(x.begin(), upper) - 1;  // the interval [x_k, x_{k+1}] holding xg (or an end one)
  const double dx = x[k + 1] - x[k];
  const double u = (xg - x[k]) / dx;
  const double w = std::clamp(u, 0.0, 1.0);
  const double curvature = u == w ? (slope[k + 1] - slope[k]) / dx : 0.0;  // none where the path is held
  return {(1 - w) * height[k] + w * height[k + 1], (1 - w) * slope[k] + w * slope[k + 1], curvature};
}

}  // namespace landsim::control
