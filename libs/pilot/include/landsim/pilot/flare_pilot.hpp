#pragma once
// docs/specification.md §9 ([A] §3): the flare below H_flare, the same compensatory structure on
//   Δh2 = h − H_flare,   δB = δB_trim(θ = −3°, h = H_flare) + Δδ_flare,   gain K_y (0.075…3.0).
// Below H_flare Δh2 < 0, so a positive K_y pulls (δB decreases: trailing edge up, nose up).
// Unit of K_y: rad of elevator per metre (SI, docs/specification.md §0); the seed's range 0.075…3.0 is read in degrees
// per metre (docs/pilot-landing.md).
#include "landsim/pilot/compensatory_pilot.hpp"

namespace landsim::pilot {

class FlarePilot {
 public:
  // p.gain = K_y; ranges kFlareRanges (throws). Starts at H_flare from the trim elevator there: Δδ_flare = 0 and the
  // perceived Δh2 steady at 0 (the seed's start of the flare).
  FlarePilot(const CompensatoryParameters& p, double dt, double flare_height, double trim_elevator_at_flare);

  // Frame k: height in m → δB, rad.
  double elevator(double height);
  // Bumpless start from the current elevator (e.g. the glideslope pilot's last output), the current Δh2 taken steady.
  void take_over(double current_elevator, double height);
  // Bumpless takeover keeping the delay line.
  void align(double current_elevator);

  double flare_height() const { return flare_height_; }
  double trim_elevator() const { return trim_; }
  const CompensatoryPilot& model() const { return model_; }

 private:
  CompensatoryPilot model_;
  double flare_height_;
  double trim_;
};

}  // namespace landsim::pilot
