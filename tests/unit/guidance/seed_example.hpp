#pragma once
// [S] §3: the numerical example of Table 2 — ship NNE (course 22.5°, drift 10°) at 20 kt, line 45° off the ship's
// centreline (A_П = 67.5°), wind 10 m/s blowing to 135°, W'_П = 300 km/h, γ0 = 35° (printed "350°",
// docs/specification.md §14).
#include <numbers>

#include "landsim/core/units.hpp"
#include "landsim/guidance/approach_line.hpp"
#include "landsim/guidance/min_time_guidance.hpp"

namespace guidance_test {

inline landsim::guidance::GuidanceProblem seed_problem(double z0, double psi0_deg) {
  using namespace landsim;
  const double deg = units::kDeg;
  const auto on_line = guidance::line_conditions(67.5 * deg, 20 * units::kKnot, 32.5 * deg, 10.0, 135 * deg);
  const auto flight = guidance::flight_for_relative_speed(300 / 3.6, on_line);
  guidance::GuidanceProblem p;
  p.airspeed = flight.airspeed;
  p.on_line = on_line;
  p.bank_limit = 35 * deg;
  p.heading = psi0_deg * deg;
  p.lateral_offset = z0 * p.airspeed * p.airspeed / p.gravity;  // z0 is given normalised (5)
  return p;
}

}  // namespace guidance_test
