#pragma once
// The ship (docs/specification.md §4, [S] eq. 28–29): straight motion at constant course ψK and ground speed WK with
// drift angle α (track = ψK + α); the final-approach line passes through the touchdown point at the bearing Δψ_ПK from
// the ship's centreline and moves with it. Deck motion is beyond the seed: off unless the ship has a seaway (issue 17,
// seaway.hpp), then its heave, pitch and roll ride on the straight motion.
#include <Eigen/Core>
#include <cmath>
#include <memory>

#include "landsim/ship/seaway.hpp"

namespace landsim::ship {

struct ShipParameters {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // touchdown point at t = 0, runway (world) axes, m
  double course = 0;        // ψK, rad, same sense as ψ (positive to the left of the world X axis)
  double speed = 0;         // WK, m/s over ground
  double drift = 0;         // α, rad: the track is ψK + α
  double approach_bearing = 0;  // Δψ_ПK, rad, of the final-approach line from the centreline
  std::shared_ptr<const ShipMotion> motion;  // in a seaway; none: still water
};

struct ShipState {
  double t = 0;
  Eigen::Vector3d touchdown_point;  // world axes, m
  Eigen::Vector3d velocity;         // world axes, m/s
  double course = 0;                // ψK
  double approach_heading = 0;      // heading of the final-approach line, ψK + Δψ_ПK
  DeckMotion motion;                // heave, pitch, roll about the straight motion (zero in still water)
};

// A state as the run's files keep it (the control services' input journal, the recorder's checkpoint): t, the touchdown
// point, the velocity, the course, the approach heading and the deck motion's eight values, in this order.
inline constexpr int kShipStateValues = 17;
inline void write_values(const ShipState& s, double* out) {
  const DeckMotion& m = s.motion;
  const double v[kShipStateValues] = {s.t, s.touchdown_point.x(), s.touchdown_point.y(), s.touchdown_point.z(),
                                      s.velocity.x(), s.velocity.y(), s.velocity.z(), s.course, s.approach_heading,
                                      m.heave, m.pitch, m.roll, m.heave_rate, m.pitch_rate, m.roll_rate,
                                      m.touchdown_height, m.touchdown_climb_rate};
  for (int i = 0; i < kShipStateValues; ++i) out[i] = v[i];
}
inline ShipState ship_state_of(const double* v) {
  return {v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, v[7], v[8],
          DeckMotion{v[9], v[10], v[11], v[12], v[13], v[14], v[15], v[16]}};
}

// Pure: the ship's state at time t.
inline ShipState ship_state(const ShipParameters& p, double t) {
  const double track = p.course + p.drift;
  // ψ positive to the left (towards −Z): a heading ψ points along (cos ψ, 0, −sin ψ).
  const Eigen::Vector3d v(p.speed * std::cos(track), 0.0, -p.speed * std::sin(track));
  return {t, p.start + v * t, v, p.course, p.course + p.approach_bearing, p.motion ? p.motion->at(t) : DeckMotion{}};
}

// The state a time t after a published one (inside a frame): carried on at its velocity, straight, and its motion
// at its rates. Over a 10 ms frame the error is the motion's acceleration times dt²/2 in position (some 10⁻⁵ m) and
// times dt in rate (a few mm/s at a touchdown point 300 m from the centre of motion in sea state 4's long waves).
inline ShipState advanced(const ShipState& s, double t) {
  if (t == s.t) return s;
  const double dt = t - s.t;
  DeckMotion m = s.motion;
  m.heave += m.heave_rate * dt, m.pitch += m.pitch_rate * dt, m.roll += m.roll_rate * dt;
  m.touchdown_height += m.touchdown_climb_rate * dt;
  return {t, s.touchdown_point + s.velocity * dt, s.velocity, s.course, s.approach_heading, m};
}

}  // namespace landsim::ship
