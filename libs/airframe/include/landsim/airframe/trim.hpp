#pragma once
// Steady straight flight (docs/specification.md §1): level or at a flight-path angle, at an airspeed and height, in a
// constant wind, wings level. Unknowns α, β, ϑ, δT, δB, δH, δэ (and ψ when a ground track is asked for); equations
// V̇ = 0, ω̇ = 0 and the flight-path (and track) condition, solved by MINPACK's hybrid Powell method (Eigen).
#include <optional>

#include "landsim/airframe/dynamics.hpp"

namespace landsim::airframe {

struct TrimRequest {
  double airspeed = 0;               // m/s, true airspeed
  double flight_path = 0;            // rad, negative descending
  bool flight_path_over_ground = false;  // false: relative to the air mass; true: of the ground velocity
  double height = 0;                 // m
  double x = 0, z = 0;               // Xg, Zg of the trim point, m
  double heading = 0;                // ψ, rad (used when no track is given)
  std::optional<double> track;       // ground track, rad, same sense as ψ: solve for ψ (crab into the wind)
  Environment environment;
};

struct TrimResult {
  State x;
  Controls u;
  double alpha = 0, beta = 0;  // rad (α is the wing angle, α_φ + α_кр)
  double lift_coefficient = 0, drag_coefficient = 0;
  double residual = 0;         // max |equation| at the solution
};

// Throws std::runtime_error when no trim exists (the solver fails, or δT leaves 0…1) with what was asked.
TrimResult trim(const Aircraft& ac, const Configuration& cfg, const TrimRequest& request, const ModelOptions& opt = {});

}  // namespace landsim::airframe
