#pragma once
// docs/specification.md §9: the lateral pilot, the compensatory structure of [A] §3 on the localizer lateral deviation
// Z (m, the navigation Z coordinate of docs/specification.md §3, Zg positive right of the centreline), producing a
// bank-angle command:
//   Δδ = K·(T1·p + 1)/(T_D·p + 1)·e^(−τp)·Z,   γ_cmd = −Δδ, limited to ±bank_limit.
// Signs (docs/specification.md §0): γ positive right wing down turns the aircraft right (towards +Zg), so right of the
// centreline (Z > 0) the pilot banks left (γ_cmd < 0): K > 0 is the stabilising sign. Bank → Z is a double integrator
// (Z̈ ≈ g·γ for a small heading error), so the loop needs the lead to exceed the lag (T1 > T_D, docs/pilot.md).
#include "landsim/core/units.hpp"
#include "landsim/pilot/compensatory_pilot.hpp"

namespace landsim::pilot {

class LateralPilot {
 public:
  // p.gain = K, rad of bank per metre of Z; ranges kLateralRanges (throws). Starts on the centreline, wings level.
  LateralPilot(const CompensatoryParameters& p, double dt, double bank_limit = 30.0 * units::kDeg);

  // Frame k: Z in m → γ_cmd, rad.
  double bank_command(double z);
  // Bumpless takeover from the current bank, the current Z taken as a steady history.
  void take_over(double current_bank, double z);
  // Bumpless takeover keeping the delay line.
  void align(double current_bank);

  double bank_limit() const { return bank_limit_; }
  const CompensatoryPilot& model() const { return model_; }

 private:
  double limited(double bank) const;

  CompensatoryPilot model_;
  double bank_limit_;
};

}  // namespace landsim::pilot
