#pragma once
// The landing axes of the deck (docs/specification.md §0's runway axes carried by the ship of docs/specification.md
// §4): origin at the ship's touchdown point, X along the final-approach line's heading ψK + Δψ_ПK, Y up, Z to the
// right. The ship moves straight at constant speed, so these axes are inertial: an aircraft's air-relative motion is
// the same in them, and the automatic landing of docs/specification.md §5–§7, written for a runway at rest, lands on
// the deck when it is given the position, heading and ground velocity in them (the air mass then moves at wind − ship
// velocity: a headwind of WK on a line along the centreline). Rotation about the vertical only: attitudes other than ψ,
// body rates and body velocities' magnitudes are unchanged (docs/ship-landing.md).
#include <Eigen/Core>
#include <cmath>

#include "landsim/ship/ship.hpp"

namespace landsim::ship {

struct DeckRelative {
  Eigen::Vector3d position;  // m, from the touchdown point
  Eigen::Vector3d velocity;  // m/s, relative to the ship
  double heading = 0;        // ψ relative to the approach line, rad, in (−π, π]
};

// The unit vectors of a line of heading ψL in the world axes. ψ positive nose left (docs/specification.md §0): along
// the line (cos ψL, 0, −sin ψL), to its right (sin ψL, 0, cos ψL).
struct LineAxes {
  Eigen::Vector3d along, right;
};
inline LineAxes line_axes(double heading) {
  return {{std::cos(heading), 0.0, -std::sin(heading)}, {std::sin(heading), 0.0, std::cos(heading)}};
}

// position, velocity: world (landing) axes; heading: ψ in the world axes.
inline DeckRelative deck_relative(const ShipState& ship, const Eigen::Vector3d& position,
                                  const Eigen::Vector3d& velocity, double heading) {
  const LineAxes a = line_axes(ship.approach_heading);
  const Eigen::Vector3d d = position - ship.touchdown_point, w = velocity - ship.velocity;
  return {{d.dot(a.along), d.y(), d.dot(a.right)}, {w.dot(a.along), w.y(), w.dot(a.right)},
          std::remainder(heading - ship.approach_heading, 2.0 * M_PI)};
}

// A world point is over the deck when it is past the ramp: along the final-approach line from the touchdown point,
// at least ramp_x (m, negative: the ramp is before the touchdown point; a deck landing's tolerances.threshold_x).
// Before it is the sea, at Yg = 0.
inline bool over_deck(const ShipState& ship, const Eigen::Vector3d& point, double ramp_x) {
  return (point - ship.touchdown_point).dot(line_axes(ship.approach_heading).along) >= ramp_x;
}

// The deck's surface under a world point over it (issue 17: a ship in a seaway): a plane through the touchdown
// point at its height, tilted by the ship's pitch along the centreline and its roll across it — height above the
// world's Yg = 0, m, and its climb rate, m/s (the ship's rotation rates; its straight motion is level). Small angles.
inline double deck_height(const ShipState& ship, const Eigen::Vector3d& point) {
  const LineAxes c = line_axes(ship.course);
  const Eigen::Vector3d d = point - ship.touchdown_point;
  return ship.touchdown_point.y() + ship.motion.touchdown_height + d.dot(c.along) * ship.motion.pitch -
         d.dot(c.right) * ship.motion.roll;
}
inline double deck_climb_rate(const ShipState& ship, const Eigen::Vector3d& point) {
  const LineAxes c = line_axes(ship.course);
  const Eigen::Vector3d d = point - ship.touchdown_point;
  return ship.motion.touchdown_climb_rate + d.dot(c.along) * ship.motion.pitch_rate - d.dot(c.right) * ship.motion.roll_rate;
}

// The deck's slope along a heading ψ (rad, positive: rising ahead): the pitch along the centreline and the roll
// across it, seen along ψ.
inline double deck_slope_along(const ShipState& ship, double heading) {
  const double bearing = heading - ship.course;
  return std::cos(bearing) * ship.motion.pitch + std::sin(bearing) * ship.motion.roll;
}

// Still air as it moves over the deck, in the deck's axes: −WK along and across the line (the nominal air of a deck
// landing, Vehicle::nominal_wind).
inline Eigen::Vector3d air_over_deck(const ShipState& ship) {
  return deck_relative(ship, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0).velocity;
}

}  // namespace landsim::ship
