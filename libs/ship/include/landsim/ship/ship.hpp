#pragma once
// The ship (SPEC §4, [S] eq. 28–29): straight motion at constant course ψK and ground speed WK with drift angle
// α (track = ψK + α); the final-approach line passes through the touchdown point at the bearing Δψ_ПK from the
// ship's centreline and moves with it. Deck motion is beyond the seed (off).
#include <Eigen/Core>
#include <cmath>

namespace landsim::ship {

struct ShipParameters {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // touchdown point at t = 0, runway (world) axes, m
  double course = 0;        // ψK, rad, same sense as ψ (positive to the left of the world X axis)
  double speed = 0;         // WK, m/s over ground
  double drift = 0;         // α, rad: the track is ψK + α
  double approach_bearing = 0;  // Δψ_ПK, rad, of the final-approach line from the centreline
};

struct ShipState {
  double t = 0;
  Eigen::Vector3d touchdown_point;  // world axes, m
  Eigen::Vector3d velocity;         // world axes, m/s
  double course = 0;                // ψK
  double approach_heading = 0;      // heading of the final-approach line, ψK + Δψ_ПK
};

// Pure: the ship's state at time t.
inline ShipState ship_state(const ShipParameters& p, double t) {
  const double track = p.course + p.drift;
  // ψ positive to the left (towards −Z): a heading ψ points along (cos ψ, 0, −sin ψ).
  const Eigen::Vector3d v(p.speed * std::cos(track), 0.0, -p.speed * std::sin(track));
  return {t, p.start + v * t, v, p.course, p.course + p.approach_bearing};
}

// The state a time t after a published one (a touchdown inside a frame): carried on at its velocity, straight.
inline ShipState advanced(const ShipState& s, double t) {
  if (t == s.t) return s;
  return {t, s.touchdown_point + s.velocity * (t - s.t), s.velocity, s.course, s.approach_heading};
}

}  // namespace landsim::ship
