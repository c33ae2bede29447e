#pragma once
// docs/specification.md §10, [A] §3: the allowable flare-height zone [H_min, H_max] of a pilot (T_D, T1, τ), a thrust
// law Ri and a gain K_y — the flare-start heights from which the touchdown is within the tolerances (below H_min the
// sink rate is too high, above H_max the touchdown too long; a flare that bleeds the speed is out at any height) — and
// the optimum max ΔH_allowable / H_opt over (Ri, K_y), H_opt the zone's centre. Directed search, not a blind grid: a
// coarse scan of heights, bisection on each edge of the widest interval that passes; golden-section search on log K_y
// per law. The flights themselves are the caller's (a FlareTrialFunction), so the search stays pure.
#include <functional>
#include <vector>

#include "landsim/control/vertical_guidance.hpp"

namespace landsim::pilot {

enum class FlareOutcome { kWithin, kTooHard, kTooLong, kTooShort, kTooSlow, kOther };
const char* to_string(FlareOutcome o);

struct FlareTrial {
  FlareOutcome outcome = FlareOutcome::kOther;
  double sink_rate = 0;       // m/s at touchdown
  double past_threshold = 0;  // m
  double airspeed = 0;        // m/s at touchdown
  bool touched_down = false;  // false: stalled, diverged or floated away (outcome kOther)
};

using FlareTrialFunction = std::function<FlareTrial(double flare_height, control::FlareThrust law, double k_y)>;

struct ZoneSearch {
  double lowest = 3.0, highest = 45.0;  // flare heights scanned, m
  double scan_step = 1.0;               // m (the zones of the 747 are 1–6 m wide)
  double tolerance = 0.1;               // m, of each edge
};

struct FlareZone {
  control::FlareThrust law = control::FlareThrust::kR2;
  double k_y = 0;                 // rad/m
  double h_min = 0, h_max = 0;    // m; empty if h_max <= h_min
  int trials = 0;
  bool empty() const { return !(h_max > h_min); }
  double optimum() const { return 0.5 * (h_min + h_max); }                     // H_opt
  double relative_width() const { return empty() ? 0.0 : (h_max - h_min) / optimum(); }  // ΔH_allowable / H_opt
};

FlareZone find_flare_zone(const FlareTrialFunction& fly, control::FlareThrust law, double k_y,
                          const ZoneSearch& search = {});

struct GainSearch {
  double k_min, k_max;  // rad/m (the seed's 0.075…3.0 deg/m)
  int coarse = 5;       // log-spaced gains scanned first
  int golden_steps = 6; // golden-section refinements around the best
};

struct FlareOptimum {
  FlareZone best;
  std::vector<FlareZone> evaluated;  // every zone computed, for the chart
};

FlareOptimum optimise_flare(const FlareTrialFunction& fly, const std::vector<control::FlareThrust>& laws,
                            const GainSearch& gains, const ZoneSearch& search = {});

}  // namespace landsim::pilot
