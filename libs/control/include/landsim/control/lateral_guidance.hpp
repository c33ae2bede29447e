#pragma once
// docs/specification.md §7, [Z]: vectoring and localizer capture. The aircraft holds the vectoring heading until the
// navigation Z coordinate is inside Zзад (libs/control/localizer_turn), then the capture law brings the track onto the
// course:
//   χ_cmd = −atan(Z / L),  γ_cmd = atan(V k_χ (χ_cmd − χ) / g), limited to the bank limit,
// χ the ground track relative to the course (positive towards +Z), L = 2ζV/ω and k_χ = 2ζω, so that near the
// course Z̈ + 2ζω Ż + ω² Z = 0; far from it the track command saturates at ±90° and the bank at its limit: the turn
// onto the course is this law in saturation. Ground referenced: a crosswind is flown by crabbing, not banking.
// The [Z] comparison: with `start_on_linear_zone` the turn starts only when |εk| enters the 2.4° linear zone.
#include <optional>

#include "landsim/core/units.hpp"
#include "landsim/nav/ils.hpp"

namespace landsim::control {

enum class LateralMode { kVectoring, kCapture };

// docs/specification.md §7: the bank allowed near the ground, F(H) = 0.28·H + 2° (H in m) for 15 ≤ H ≤ 100 m, 30°
// above; below 15 m held at F(15) = 6.2° (the seed gives no value there). rad.
double bank_limit(double height);

// The capture law above on its own, for any straight line (also the moving ship's, ship_line_guidance): Z, Ż, Ẋ
// relative to the line (m, m/s), `speed` the speed over it (m/s), ω (rad/s), ζ; the bank within ±max_bank (rad).
double line_capture_bank(double z, double z_rate, double along_rate, double speed, double frequency, double damping,
                         double max_bank);

struct LateralGuidanceParams {
  double vectoring_heading = 0;  // ψ of the vectoring, rad (ψ positive nose left, the course at ψ = 0)
  double k_heading = 1.5;        // bank per heading error while vectoring (as the holds)
  double capture_frequency = 0.12;  // ω, rad/s
  double capture_damping = 0.9;     // ζ
  double max_bank = 30.0 * units::kDeg;      // rad
  bool crosswind_lead = true;       // Zупр of [Z] (localizer_turn.hpp); false: Zупр = 0
  std::optional<double> k_wind;     // K_wind, s; unset: crosswind_lead_gain(Δφвект)
  bool start_on_linear_zone = false;  // the εk-only comparison of [Z]
  bool start_in_capture = false;      // on the course already: the capture law from the start (the deck landing)
};

struct LateralInput {
  double t;
  double heading;        // ψ, rad
  double z;              // Z, m
  double z_rate;         // Ż, m/s
  double along_rate;     // Ẋ, m/s
  double ground_speed;   // m/s
  double airspeed;       // m/s
  nav::IlsDeviation ils;
};

class LateralGuidance {
 public:
  LateralGuidance(LateralGuidanceParams p, nav::IlsGeometry ils);
  double bank_command(const LateralInput& in);
  LateralMode mode() const { return mode_; }
  std::optional<double> turn_start() const { return turn_start_; }

 private:
  LateralGuidanceParams p_;
  nav::IlsGeometry ils_;
  LateralMode mode_;
  std::optional<double> turn_start_;
};

}  // namespace landsim::control
