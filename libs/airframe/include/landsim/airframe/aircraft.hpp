#pragma once
// An aircraft as data (docs/specification.md §1, docs/architecture.md "JSBSim's aircraft files"): mass, inertia,
// geometry, thrust, gear and one coefficient set per flap/gear configuration, all in SI and the seed's axes
// (docs/specification.md §0).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace landsim::airframe {

// The coefficient model of [A] §2 (docs/specification.md §1), per radian, seed axes. Rate terms use ω̄ = ω·l/(2V) for
// ωx, ωy (l = span) and ω̄ = ω·b/V for ωz and α̇ (b = mean aerodynamic chord), as printed.
// Members marked "extension" are not in the printed form; zero reproduces it exactly.
struct Coefficients {
  // Cy = Cy0 + Cy^α·α + Cy^δB·δB + Cy^φ·φ  (+ (Cy^ω̄z·ωz + Cy^ᾱ·α̇)·b/V, extension)
  double cy0 = 0, cy_alpha = 0, cy_elevator = 0, cy_stabilizer = 0;
  double cy_pitch_rate = 0, cy_alpha_dot = 0;  // extension (CLq, CLα̇ of US data sets)
  // Cx = Cx0 + A·Cy + B·Cy² + Cx^δB·δB + Cx^φ·φ  (Cy without the rate terms, as printed)
  double cx0 = 0, cx_a = 0, cx_b = 0, cx_elevator = 0, cx_stabilizer = 0;
  // Cz = Cz^β·β + Cz^δH·δH
  double cz_beta = 0, cz_rudder = 0;
  // mx = mx^δэ·δэ + mx^β·β + mx^δH·δH + (mx^ω̄x·ωx + mx^ω̄y·ωy)·l/(2V)
  double mx_aileron = 0, mx_beta = 0, mx_rudder = 0, mx_roll_rate = 0, mx_yaw_rate = 0;
  // my = my^β·β + my^δH·δH + (my^ω̄x·ωx + my^ω̄y·ωy + my^β̄·β̇)·l/(2V)  (+ my^δэ·δэ, extension)
  double my_beta = 0, my_rudder = 0, my_roll_rate = 0, my_yaw_rate = 0, my_beta_dot = 0;
  double my_aileron = 0;  // extension (Cnδa, adverse aileron yaw)
  // mz = mz0 + mz^α·α + mz^δB·δB + mz^φ·φ + (mz^ω̄z·ωz + mz^ᾱ·α̇)·b/V + Cy·(x̄T − 25)·0.01
  double mz0 = 0, mz_alpha = 0, mz_elevator = 0, mz_stabilizer = 0, mz_pitch_rate = 0, mz_alpha_dot = 0;
};

// The range of air-relative states over which the linear coefficient model is trusted; leaving it stops a run.
// (Attitude is not part of it: the aerodynamics do not depend on it.)
struct ValidityRange {
  double alpha_min = -0.1, alpha_max = 0.3;  // rad
  double beta_max = 0.3;                     // rad, |β|
  double airspeed_min = 40, airspeed_max = 200;  // m/s
  // The loadings the data may be flown at (optional; a scenario's `loading:` needs them, docs/aircraft-file.md).
  std::optional<double> mass_min, mass_max;  // kg
  std::optional<double> cg_min, cg_max;      // x̄T, % MAC
};

struct Configuration {
  std::string name;
  double flaps = 0;          // rad, for reports
  bool gear_down = false;
  double stabilizer = 0;     // φ, rad
  Coefficients coefficients;
};

struct Aircraft {
  std::string name;
  double mass = 0;                      // kg
  double ix = 0, iy = 0, iz = 0, ixy = 0;  // kg·m², body axes; Ixy = ∫x1·y1 dm
  double wing_area = 0;                 // S, m²
  double span = 0;                      // l, m
  double chord = 0;                     // b (mean aerodynamic chord), m
  double cg = 25;                       // x̄T, % MAC
  double wing_setting = 0;              // α_кр, rad: α = α_φ + α_кр
  double thrust_max = 0;                // Fmax at ρ0, N
  double thrust_angle = 0;              // φp, rad, positive tilts the thrust towards +y1
  Eigen::Vector3d main_gear = Eigen::Vector3d::Zero();  // one main-gear contact point, body axes, m; mirrored in z
  ValidityRange validity;
  std::vector<Configuration> configurations;

  const Configuration& configuration(const std::string& name) const;
};

}  // namespace landsim::airframe
