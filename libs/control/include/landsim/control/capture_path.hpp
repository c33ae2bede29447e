#pragma once
// docs/specification.md §13, [A] §2: the anthropocentric glideslope capture as the autoland flies it — the vertical
// path of the modelled pilot's optimal capture (the §11 solution, libs/sim desired_trajectory) as the height of the
// centre of mass versus the along-track distance Xg, from where the capture begins to where it has joined the
// glideslope (tf). The autoland follows it with VerticalGuidance's profile form: Vy_cmd = (dH/dXg)·Ẋg + k_H (H_path(Xg)
// − H).
#include <vector>

namespace landsim::control {

struct CapturePath {
  std::vector<double> x;       // Xg, m, strictly increasing
  std::vector<double> height;  // Yg of the centre of mass, m
  std::vector<double> slope;   // dYg/dXg of the pilot's path (his Ẏg/Ẋg), at the same samples

  struct Point {
    double height;     // m
    double slope;      // dH/dXg
    double curvature;  // d²H/dXg², 1/m (the slope's difference quotient over the interval)
  };
  // The path at Xg, linear between samples, held at the ends. Throws std::logic_error with fewer than 2 samples.
  Point at(double xg) const;
  double start() const { return x.front(); }  // Xg where the capture begins
  double end() const { return x.back(); }     // Xg where it has joined the glideslope
  bool operator==(const CapturePath&) const = default;  // every sample equal (the path received equals the one solved)
};

}  // namespace landsim::control
