// docs/specification.md §14, [S] (1)–(3), (28), (29).
#include "landsim/guidance/approach_line.hpp"

#include <cmath>
#include <stdexcept>

namespace landsim::guidance {

Eigen::Vector2d resolve_on_line(double line_azimuth, double speed, double direction) {
  // (28)/(29): [cos A sin A; −sin A cos A] · (north, east) components.
  const Eigen::Vector2d north_east(speed * std::cos(direction), speed * std::sin(direction));
  Eigen::Matrix2d to_line;
  to_line << std::cos(line_azimuth), std::sin(line_azimuth), -std::sin(line_azimuth), std::cos(line_azimuth);
  return to_line * north_east;
}

LineConditions line_conditions(double line_azimuth, double ship_speed, double ship_track, double wind_speed,
                               double wind_direction) {
  const Eigen::Vector2d ship = resolve_on_line(line_azimuth, ship_speed, ship_track);
  const Eigen::Vector2d wind = resolve_on_line(line_azimuth, wind_speed, wind_direction);
  return {ship.x(), ship.y(), wind.x(), wind.y()};
}

LineFlight flight_for_relative_speed(double relative_speed, const LineConditions& c) {
  // (2): V = ‖W'_П i_П + W_K − U‖, tg ψ_П = (W_K,Z − U_Z) / (W'_П + W_K,X − U_X).
  const double along = relative_speed + c.ship_along - c.wind_along;
  const double across = c.ship_across - c.wind_across;
  return {std::hypot(along, across), std::atan2(across, along), relative_speed};
}

LineFlight flight_for_airspeed(double airspeed, const LineConditions& c) {
  // (3): sin ψ_П = (W_K,Z − U_Z) / V, W'_П = V cos ψ_П + U_X − W_K,X.
  const double s = (c.ship_across - c.wind_across) / airspeed;
  if (!(std::abs(s) < 1.0)) throw std::invalid_argument("guidance: the crosswind relative to the ship exceeds V");
  const double heading = std::asin(s);
  return {airspeed, heading, airspeed * std::cos(heading) + c.wind_along - c.ship_along};
}

}  // namespace landsim::guidance
