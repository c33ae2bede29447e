#pragma once
// The Summary pair (run.idl), beside the step topics' pairs of messages.hpp: a finished vehicle's result as the
// recorder sends it, and the result the orchestrator rebuilds from it for the run's summary.json and table. Only the
// figures the message carries come back: the states of `last` and `landing` hold position and attitude, the rest zero.
#include <string>

#include "landsim/core/state.hpp"
#include "landsim/sim/vehicle_result.hpp"
#include "run.h"

namespace landsim::services {

inline landsim::msg::Summary summary_message(unsigned vehicle, const std::string& name, const sim::VehicleResult& result) {
  const sim::Sample& last = result.last;
  landsim::msg::Summary m;
  m.vehicle(vehicle);
  m.name(name.substr(0, 64));
  m.end(std::string(sim::end_reason_name(result.reason)));
  m.message(result.message.substr(0, 256));
  m.t(last.t);
  m.x(last.x[kXg]);
  m.height(last.x[kYg]);
  m.z(last.x[kZg]);
  m.sink_rate(-last.climb_rate);
  m.airspeed(last.airspeed);
  m.pitch(last.x[kTheta]);
  m.bank(last.x[kGamma]);
  m.heading(last.x[kPsi]);
  const sim::Sample& in_landing = result.landing;
  m.landing_x(in_landing.x[kXg]);
  m.landing_height(in_landing.x[kYg]);
  m.landing_z(in_landing.x[kZg]);
  m.landing_heading(in_landing.x[kPsi]);
  m.landing_sink_rate(-in_landing.climb_rate);
  m.landing_pitch(in_landing.x[kTheta]);
  const sim::ApproachSummary& a = result.approach;
  m.peak_load_factor(a.peak_load_factor);
  m.max_glideslope_deviation(a.max_glideslope_deviation);
  m.max_lateral_deviation(a.max_lateral_deviation);
  m.bank_limit_exceedances(a.bank_limit_exceedances);
  return m;
}

inline sim::VehicleResult result_of(const landsim::msg::Summary& m) {
  sim::VehicleResult r;
  r.vehicle = static_cast<int>(m.vehicle());
  r.reason = sim::end_reason(m.end().to_string());
  r.message = m.message();
  r.last.t = m.t();
  r.last.x = State::Zero();
  r.last.x[kXg] = m.x();
  r.last.x[kYg] = m.height();
  r.last.x[kZg] = m.z();
  r.last.x[kTheta] = m.pitch();
  r.last.x[kGamma] = m.bank();
  r.last.x[kPsi] = m.heading();
  r.last.climb_rate = -m.sink_rate();
  r.last.airspeed = m.airspeed();
  r.landing = r.last;
  r.landing.x[kXg] = m.landing_x();
  r.landing.x[kYg] = m.landing_height();
  r.landing.x[kZg] = m.landing_z();
  r.landing.x[kPsi] = m.landing_heading();
  r.landing.climb_rate = -m.landing_sink_rate();
  r.landing.x[kTheta] = m.landing_pitch();
  r.approach = {m.peak_load_factor(), m.max_glideslope_deviation(), m.max_lateral_deviation(),
                static_cast<long>(m.bank_limit_exceedances())};
  return r;
}

}  // namespace landsim::services
