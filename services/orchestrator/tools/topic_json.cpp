#include "topic_json.hpp"

namespace landsim::orchestrator {

namespace {

// names[i] = values[i], in order.
template <std::size_t N, class Array>
void put_all(TopicJson& j, const char* const (&names)[N], const Array& values) {
  for (std::size_t i = 0; i < N; ++i) j[names[i]] = values[i];
}

constexpr const char* kState[] = {"Vx1", "Vy1", "Vz1", "wx1", "wy1", "wz1", "psi", "theta", "gamma", "Xg", "Yg", "Zg"};
constexpr const char* kFlown[] = {"dT_flown", "dB_flown", "dH_flown", "dA_flown"};
constexpr const char* kControls[] = {"dT", "dB", "dH", "dA"};
constexpr const char* kWind[] = {"wind_x", "wind_y", "wind_z"};

}  // namespace

TopicJson to_json(const msg::VehicleState& m) {
  TopicJson j{{"vehicle", m.vehicle()}, {"step", m.step()}, {"t", m.t()}};
  put_all(j, kState, m.x());
  j["gear_height"] = m.gear_height();
  j["climb_rate"] = m.climb_rate();
  j["touchdown"] = m.touchdown();
  put_all(j, kFlown, m.u());
  j["engaged"] = m.engaged().to_string();
  return j;
}

TopicJson to_json(const msg::AirData& m) {
  TopicJson j{{"vehicle", m.vehicle()}, {"step", m.step()}, {"t", m.t()}};
  put_all(j, kWind, m.wind());
  j["density"] = m.density();
  return j;
}

TopicJson to_json(const msg::Controls& m) {
  TopicJson j{{"vehicle", m.vehicle()}, {"step", m.step()}, {"t", m.t()}};
  put_all(j, kControls, m.u());
  j["source"] = m.source().to_string();
  j["engaged"] = m.engaged();
  j["mode"] = m.mode().to_string();
  return j;
}

TopicJson to_json(const msg::VehicleStep& m) { return {{"vehicle", m.vehicle()}, {"step", m.step()}}; }

TopicJson to_json(const msg::VehicleEnd& m) {
  return {{"vehicle", m.vehicle()}, {"step", m.step()}, {"t", m.t()}, {"reason", m.reason().to_string()},
          {"message", m.message().to_string()}};
}

TopicJson to_json(const msg::ShipState& m) {
  const auto& p = m.touchdown_point();
  const auto& v = m.velocity();
  return {{"step", m.step()}, {"t", m.t()},  {"x", p[0]},           {"y", p[1]},
          {"z", p[2]},        {"vx", v[0]},  {"vy", v[1]},          {"vz", v[2]},
          {"course", m.course()}, {"approach_heading", m.approach_heading()}};
}

TopicJson to_json(const msg::Event& m) {
  return {{"vehicle", m.vehicle()}, {"step", m.step()}, {"t", m.t()}, {"source", m.source().to_string()},
          {"kind", m.kind().to_string()}, {"text", m.text().to_string()}};
}

TopicJson to_json(const msg::StepGrant& m) {
  return {{"step_max", m.step_max()}, {"stop", m.stop()}, {"reason", m.reason().to_string()},
          {"checkpoint", m.checkpoint()}, {"sealed", m.sealed()}};
}

TopicJson to_json(const msg::RunConfig& m) {
  return {{"run_id", m.run_id().to_string()}, {"scenario", m.scenario().to_string()}, {"vehicles", m.vehicles()},
          {"frame", m.frame()}, {"end_time", m.end_time()}, {"window", m.window()}};
}

TopicJson to_json(const msg::Summary& m) {
  return {{"vehicle", m.vehicle()},
          {"name", m.name().to_string()},
          {"end", m.end().to_string()},
          {"message", m.message().to_string()},
          {"t", m.t()},
          {"x", m.x()},
          {"height", m.height()},
          {"z", m.z()},
          {"sink_rate", m.sink_rate()},
          {"airspeed", m.airspeed()},
          {"pitch", m.pitch()},
          {"bank", m.bank()},
          {"heading", m.heading()},
          {"landing_x", m.landing_x()},
          {"landing_height", m.landing_height()},
          {"landing_z", m.landing_z()},
          {"landing_heading", m.landing_heading()},
          {"landing_sink_rate", m.landing_sink_rate()},
          {"landing_pitch", m.landing_pitch()},
          {"peak_load_factor", m.peak_load_factor()},
          {"max_glideslope_deviation", m.max_glideslope_deviation()},
          {"max_lateral_deviation", m.max_lateral_deviation()},
          {"bank_limit_exceedances", m.bank_limit_exceedances()}};
}

TopicJson to_json(const msg::ServiceLog& m) {
  return {{"host", m.host().to_string()}, {"service", m.service().to_string()}, {"offset", m.offset()},
          {"text", m.text().to_string()}, {"done", m.done()}};
}

}  // namespace landsim::orchestrator
