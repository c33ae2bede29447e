#pragma once
// docs/specification.md §14, [S] (14) and §2.1 property list: the minimum-time bank program is piecewise constant, ±γ0
// or 0, in at most three segments. The program, its characteristic points (the state at each switch) and x_m (13).
#include <array>
#include <string>

#include "landsim/guidance/lateral_model.hpp"

namespace landsim::guidance {

struct Segment {
  int bank_sign = 0;    // +1: right bank +γ0, −1: left bank −γ0, 0: wings level (a free leg)
  double duration = 0;  // normalised time Δτ
};

struct CharacteristicPoint {
  double tau = 0;  // normalised time of the point
  LineState state; // the state there; state.psi unwrapped (wrapped_heading() gives (−π, π])
};

struct BankProgram {
  static constexpr int kMaxSegments = 3;
  std::array<Segment, kMaxSegments> segments{};
  int segment_count = 0;
  // points[0] the start, points[i] the end of segment i (switching points; the last one is on the line).
  std::array<CharacteristicPoint, kMaxSegments + 1> points{};
  double total_time = 0;           // τ_m
  double along_displacement = 0;   // x_m (13), the along-line position at the end
  bool found = false;              // a program was found at all
  bool meets_along_limit = false;  // x_m ≤ x_r (13)

  // The seed's label, e.g. "{-1, 0, +1}"; "{}" when already on the line.
  std::string structure() const;
  // The seed's region name for this structure (Table 1), e.g. "Omega-0+".
  std::string region() const;
  // The bank sign at time τ (0 after the end).
  int bank_sign_at(double tau) const;
  // Switching times: the end of each segment but the last.
  std::array<double, kMaxSegments - 1> switching_times() const;
};

// Builds a program from up to three segments (zero-length ones dropped), propagating the closed-form legs
// from `start` to fill the characteristic points, τ_m and x_m.
BankProgram make_program(const LineState& start, const std::array<Segment, 3>& legs, int count, const LateralModel& m,
                         double along_limit);

// ψ wrapped to (−π, π].
double wrapped_heading(double psi);

}  // namespace landsim::guidance
