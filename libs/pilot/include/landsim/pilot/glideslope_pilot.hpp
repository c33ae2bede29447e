#pragma once
// docs/specification.md §9 ([A] §3): the pilot tracking the glideslope, the compensatory model on the height deviation
//   Δh1 = h − h_glideslope,   δB = δB_trim(θ = −3°) + Δδ_stab,   Δδ_stab from CompensatoryPilot with K = K_stab.
// Signs (docs/conventions.md): δB positive trailing edge down gives a nose-down moment, so above the glideslope
// (Δh > 0) a positive K_stab pushes: K_stab > 0 is the stabilising sign.
#include "landsim/pilot/compensatory_pilot.hpp"

namespace landsim::pilot {

class GlideslopePilot {
 public:
  // p.gain = K_stab, rad of elevator per metre above the glideslope; ranges kGlideslopeRanges (throws).
  // Starts on the glideslope at trim (zero history).
  GlideslopePilot(const CompensatoryParameters& p, double dt, double trim_elevator);

  // Frame k: heights in m → δB, rad.
  double elevator(double height, double glideslope_height);
  // Bumpless takeover from the current elevator, the current deviation taken as a steady history.
  void take_over(double current_elevator, double height, double glideslope_height);
  // Bumpless takeover by a pilot who has been watching (his delay line kept).
  void align(double current_elevator);

  double trim_elevator() const { return trim_; }
  const CompensatoryPilot& model() const { return model_; }

 private:
  CompensatoryPilot model_;
  double trim_;
};

}  // namespace landsim::pilot
