#pragma once
// Synthetic glideslope records for the identification tests and tables (docs/specification.md §9, docs/pilot.md): the
// compensatory model driven by a seeded sum-of-sines height deviation, with optional white measurement noise on Δh and
// Δδ.
#include <string>
#include <vector>

#include "landsim/pilot/compensatory_pilot.hpp"
#include "landsim/pilot/identification.hpp"

namespace landsim::pilot::testing {

struct Excitation {
  double duration = 60.0;      // s, a glideslope segment
  int components = 12;         // sines, log-spaced in frequency, each a whole number of periods over the record
  double lowest = 0.1;         // rad/s
  double highest = 6.0;        // rad/s
  double rate_amplitude = 0.3; // m/s: each sine has amplitude rate_amplitude/ω (a flat Δḣ spectrum), Δh RMS ≈ 4 m (seed 1)
  unsigned seed = 1;           // the phases
};

struct MeasurementNoise {
  double deviation = 0.0;  // m, σ of the white noise on the recorded Δh
  double output = 0.0;     // rad, σ of the white noise on the recorded Δδ
  unsigned seed = 2;
};

// The deviation the pilot sees (noise-free), at t_k = k·dt.
std::vector<double> excitation(const Excitation& e, double dt);
// The pilot's response (from a steady start, CompensatoryPilot::reset), then the measurement noise added to both.
PilotRecord synthetic_record(const CompensatoryParameters& p, double dt, const Excitation& e = {},
                             const MeasurementNoise& n = {});

struct IdentificationCase {
  std::string name;
  CompensatoryParameters truth;
};
// Parameter sets across the ranges of docs/specification.md §9 (docs/pilot.md tables).
std::vector<IdentificationCase> identification_cases();

inline constexpr double kFrameStep = 0.01;                     // s, the scenarios' frame
inline constexpr MeasurementNoise kStatedNoise{0.05, 0.0005};  // 5 cm on Δh, 0.0005 rad (0.03°) on Δδ

}  // namespace landsim::pilot::testing
