#include "landsim/sim/vehicle_result.hpp"

#include <algorithm>
#include <stdexcept>

namespace landsim::sim {

Sample make_sample(int vehicle, long step, double t, const State& x, const Controls& u, const atmosphere::AirData& air,
                   const Derived& d) {
  return {vehicle, step, t, x, u, air, d.alpha, d.beta, d.airspeed, d.normal_load_factor, d.gear_height, d.climb_rate,
          d.localizer_ddm, d.glideslope_ddm};
}

std::string_view end_reason_name(EndReason r) {
  switch (r) {
    case EndReason::kEndTime: return "end_time";
    case EndReason::kTouchdown: return "touchdown";
    case EndReason::kDiverged: return "diverged";
  }
  return "?";
}

EndReason end_reason(std::string_view name) {
  for (EndReason r : {EndReason::kEndTime, EndReason::kTouchdown, EndReason::kDiverged})
    if (name == end_reason_name(r)) return r;
  throw std::invalid_argument("no end reason '" + std::string(name) + "'");
}

bool RunResult::diverged() const {
  for (const auto& v : vehicles)
    if (v.reason == EndReason::kDiverged) return true;
  return false;
}

double RunResult::flown() const {
  double t = 0;
  for (const auto& v : vehicles) t = std::max(t, v.last.t);
  return t;
}

}  // namespace landsim::sim
