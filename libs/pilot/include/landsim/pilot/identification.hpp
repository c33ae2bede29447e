#pragma once
// docs/specification.md §9 ([A] §3: "the values of T_D, T1, τ for a given pilot are estimated on board on test segments
// of the glideslope by parametric identification"): (T_D, T1, τ, K) of the compensatory model from a recorded segment,
// by output-error least squares. The model output is linear in (K, K·T1, the lag state at the start of the fit) for
// fixed (T_D, τ), so those are eliminated by linear least squares (variable projection) and the projected output error
// is minimised over (T_D, τ): a coarse grid, then Levenberg–Marquardt (Eigen). Method and accuracy: docs/pilot.md.
#include <cstddef>
#include <vector>

#include "landsim/pilot/compensatory_pilot.hpp"

namespace landsim::pilot {

// A recorded segment at a fixed step: the measured deviation Δh (m) and the pilot's output Δδ (rad) at t_k = k·dt.
struct PilotRecord {
  double dt;
  std::vector<double> deviation;
  std::vector<double> output;
};

struct IdentificationOptions {
  double tau_max = 1.0;         // s: τ is searched in [0, tau_max]; the burn-in is ⌊tau_max/dt⌋ + 2 samples
                                // plus 8/prefilter_bandwidth s
  double tau_grid_step = 0.02;  // s: the coarse grid in τ
  double td_min = 0.05;         // s: the coarse grid in T_D (log-spaced); the refinement may leave it
  double td_max = 10.0;
  int td_grid = 16;
  // rad/s: the same low-pass (two first-order lags) on Δh and Δδ before the fit, against the errors-in-variables bias
  // of noise on Δh; 0 = none. Keep it at or above the top of the excitation's
  // band (the pilot's own band, a few rad/s).
  double prefilter_bandwidth = 6.0;
};

struct IdentificationResult {
  CompensatoryParameters parameters;
  // The identified model driven by the recorded Δh (its lag state at first_fitted fitted) against the recorded Δδ:
  double rms_residual;            // of Δδ over the fitted samples, rad
  double variance_accounted_for;  // VAF = 1 − Σe²/Σ(Δδ − mean)², 1 for a perfect fit
  std::size_t first_fitted;       // index of the first sample in the cost (after the burn-in)
  std::vector<double> fitted_output;  // the model's Δδ on samples first_fitted … end
  int evaluations;                // projected-residual evaluations (grid + refinement)
  bool within_glideslope_ranges;  // the estimate lies in kGlideslopeRanges
};

// Throws std::invalid_argument on a bad record (dt ≤ 0, unequal lengths, too short for the burn-in and the fit).
IdentificationResult identify(const PilotRecord& record, const IdentificationOptions& options = {});

}  // namespace landsim::pilot
