#pragma once
// Mean wind in runway axes (docs/specification.md §2): a constant speed and direction, optionally scaled with height by
// the logarithmic profile of MIL-F-8785C §3.7.2.1 (W(h) = W_ref·ln(h/z0)/ln(h_ref/z0)), z0 the roughness length.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace landsim::atmosphere {

struct MeanWind {
  Eigen::Vector3d at_reference = Eigen::Vector3d::Zero();  // (X, Y, Z) runway axes, m/s, at the reference height
  bool shear = false;
  double reference_height = 6.096;  // m (20 ft, the MIL-F-8785C reference)
  double roughness = 0.0457;        // m (0.15 ft, MIL-F-8785C Category C terminal flight phase)

  Eigen::Vector3d at(double height) const {
    if (!shear) return at_reference;
    const double h = std::max(height, roughness);
    return at_reference * (std::log(h / roughness) / std::log(reference_height / roughness));
  }
};

// Wind direction conventions: meteorological = the direction the wind blows FROM, navigational = the
// direction it blows TO; both as true bearings, like the runway heading. Returns (X, 0, Z) in runway axes.
enum class WindConvention { kMeteorological, kNavigational };

inline Eigen::Vector3d wind_in_runway_axes(double speed, double bearing, WindConvention convention,
                                           double runway_heading) {
  const double to = convention == WindConvention::kMeteorological ? bearing + M_PI : bearing;
  const double rel = to - runway_heading;  // Zg points to the right of the runway: bearing heading + 90°
  return {speed * std::cos(rel), 0.0, speed * std::sin(rel)};
}

}  // namespace landsim::atmosphere
