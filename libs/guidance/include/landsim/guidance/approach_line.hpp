#pragma once
// docs/specification.md §14, [S] §1 and §3: the final-approach line (ПП) moves with the ship; what the aircraft must
// fly on it. Ground vectors are resolved on the line's axes by (28), (29): X along the line, Z to its right. On the
// line the air velocity V, the wind U and the ship's ground velocity W_K satisfy (1): V + U = W'_П i_П + W_K.
#include <Eigen/Core>

namespace landsim::guidance {

// Ship ground velocity and wind, resolved on the line (m/s): X along the line, Z to the right of it.
struct LineConditions {
  double ship_along = 0.0;   // W_K,X
  double ship_across = 0.0;  // W_K,Z
  double wind_along = 0.0;   // U_X
  double wind_across = 0.0;  // U_Z
};

// (28), (29): a horizontal ground vector of magnitude `speed` towards the azimuth `direction` (rad, from north,
// clockwise; for the wind its navigational direction, where it blows to) resolved on the line of azimuth
// `line_azimuth` A_П: (along, across).
Eigen::Vector2d resolve_on_line(double line_azimuth, double speed, double direction);

// Ship moving on the ground track ПУ = course + drift at `ship_speed`, wind of `wind_speed` blowing to
// `wind_direction`, line of azimuth A_П = ship course + Δψ_П,К: (28) and (29) together.
LineConditions line_conditions(double line_azimuth, double ship_speed, double ship_track, double wind_speed,
                               double wind_direction);

// What the aircraft flies when it is on the line.
struct LineFlight {
  double airspeed;        // V, m/s
  double heading;         // ψ_П, rad: air heading relative to the line, positive to the right
  double relative_speed;  // W'_П, m/s: ground speed along the line relative to the ship
};

// (2): the speed relative to the ship W'_П is given; V and ψ_П follow.
LineFlight flight_for_relative_speed(double relative_speed, const LineConditions& c);
// (3): the airspeed V is given; ψ_П and W'_П follow. Needs |W_K,Z − U_Z| < V (the line can be held).
LineFlight flight_for_airspeed(double airspeed, const LineConditions& c);

}  // namespace landsim::guidance
