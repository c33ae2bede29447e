#include "landsim/sim/vehicle_frame.hpp"

#include <cmath>
#include <stdexcept>

#include "landsim/airframe/trim.hpp"
#include "landsim/ship/deck_axes.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

bool moving_deck(const Scenario& s, const Vehicle& v) { return v.lands_on_deck() && s.ship && s.ship->motion; }

FrameOutcome fly_frame(const Scenario& s, const Vehicle& v, airframe::Plant& plant, long k, State& x, const Controls& u,
                       const atmosphere::AirData& air, const std::optional<ship::ShipState>& ship_at_k) {
  return fly_frame(s, v, plant, k, x, u, air, evaluation(s, v, x, u, air), ship_at_k);
}

FrameOutcome fly_frame(const Scenario& s, const Vehicle& v, airframe::Plant& plant, long k, State& x, const Controls& u,
                       const atmosphere::AirData& air, const airframe::Evaluation<double>& at_k,
                       const std::optional<ship::ShipState>& ship_at_k) {
  if (moving_deck(s, v)) {
    if (!ship_at_k) throw std::runtime_error(v.name + ": a landing on a moving deck needs the ship's state of each step");
    // The deck's surface under the centre of mass past the ramp, the ship's state of step k carried over the frame.
    plant.set_ground([ship = *ship_at_k, ramp = s.tolerances.threshold_x](double t, const State& at) {
      const ship::ShipState now = ship::advanced(ship, t);
      const Eigen::Vector3d under(at[kXg], 0.0, at[kZg]);
      return ship::over_deck(now, under, ramp) ? ship::deck_height(now, under) : 0.0;  // before the ramp: the sea
    });
  }
  const double t = static_cast<double>(k) * s.frame;
  FrameOutcome out{std::nullopt, {}, t};
  if (auto bad = divergence(s, v, t, k, x, at_k)) {
    out.end = EndReason::kDiverged;
    out.message = std::move(*bad);
    return out;
  }
  if (k >= std::lround(s.end_time / s.frame)) {
    out.end = EndReason::kEndTime;
    return out;
  }
  const airframe::PlantStep next = plant.step(x, u, air, t);
  x = next.x;
  out.t = next.t;
  if (next.touchdown) out.end = EndReason::kTouchdown;
  return out;
}

std::optional<Eigen::Vector3d> trim_point(const Vehicle& v) {
  if (!v.trim) return std::nullopt;
  return Eigen::Vector3d(v.trim->x, v.trim->height, v.trim->z);
}

InitialCondition initial_condition(const Scenario& s, const Vehicle& v, const atmosphere::AirData& air_at_trim_point) {
  // The scenario's trim was made in its own atmosphere's air there: the same air gives the same trim.
  if (!v.trim || air_at_trim_point.wind == v.trim->environment.wind) return {v.initial_state, v.initial_controls};
  airframe::TrimRequest req = *v.trim;
  req.environment.wind = air_at_trim_point.wind;
  const airframe::TrimResult r = airframe::trim(s.aircraft, s.config(v), req, s.model);
  return {r.x, r.u};
}

}  // namespace landsim::sim
