#include "landsim/sim/recorder_checkpoint.hpp"

#include "landsim/sim/checkpoint_file.hpp"

namespace landsim::sim {

namespace {

void write_sample(CheckpointOut& out, const std::string& name, const Sample& s) {
  const double d[] = {s.t, s.air.wind.x(), s.air.wind.y(), s.air.wind.z(), s.air.density, s.alpha, s.beta, s.airspeed,
                      s.normal_load_factor, s.gear_height, s.climb_rate, s.localizer_ddm, s.glideslope_ddm};
  out.integer(name + ".vehicle", s.vehicle);
  out.integer(name + ".step", s.step);
  out.integer(name + ".pilot_engaged", s.pilot_engaged);
  out.numbers(name + ".x", s.x.data(), kStateSize);
  out.numbers(name + ".u", s.u.data(), kControlSize);
  out.numbers(name + ".derived", d, 13);
}

Sample read_sample(CheckpointIn& in, const std::string& name) {
  Sample s;
  s.vehicle = static_cast<int>(in.integer(name + ".vehicle"));
  s.step = in.integer(name + ".step");
  s.pilot_engaged = in.integer(name + ".pilot_engaged") != 0;
  in.numbers(name + ".x", s.x.data(), kStateSize);
  in.numbers(name + ".u", s.u.data(), kControlSize);
  double d[13];
  in.numbers(name + ".derived", d, 13);
  s.t = d[0];
  s.air.wind = {d[1], d[2], d[3]};
  s.air.density = d[4];
  s.alpha = d[5], s.beta = d[6], s.airspeed = d[7], s.normal_load_factor = d[8], s.gear_height = d[9];
  s.climb_rate = d[10];
  s.localizer_ddm = d[11], s.glideslope_ddm = d[12];
  return s;
}

void write_approach(CheckpointOut& out, const ApproachSummary& a) {
  const double d[] = {a.peak_load_factor, a.max_glideslope_deviation, a.max_lateral_deviation};
  out.numbers("approach", d, 3);
  out.integer("bank_limit_exceedances", a.bank_limit_exceedances);
}

ApproachSummary read_approach(CheckpointIn& in) {
  double d[3];
  in.numbers("approach", d, 3);
  return {d[0], d[1], d[2], static_cast<long>(in.integer("bank_limit_exceedances"))};
}

void write_recording(CheckpointOut& out, const VehicleRecording::Snapshot& r) {
  write_approach(out, r.monitor.summary);
  out.integer("final", r.monitor.final);
  out.optional_number("last_glideslope", r.monitor.last_glideslope);
  out.integer("last_recorded", r.last_recorded);
  out.integer("has_last", r.last.has_value());
  if (r.last) write_sample(out, "last", *r.last);
  out.integer("has_ship", r.last_ship.has_value());
  if (r.last_ship) {
    double d[ship::kShipStateValues];
    ship::write_values(*r.last_ship, d);
    out.numbers("ship", d, ship::kShipStateValues);
  }
}

VehicleRecording::Snapshot read_recording(CheckpointIn& in) {
  VehicleRecording::Snapshot r;
  r.monitor.summary = read_approach(in);
  r.monitor.final = in.integer("final") != 0;
  r.monitor.last_glideslope = in.optional_number("last_glideslope");
  r.last_recorded = in.integer("last_recorded") != 0;
  if (in.integer("has_last")) r.last = read_sample(in, "last");
  if (in.integer("has_ship")) {
    double d[ship::kShipStateValues];
    in.numbers("ship", d, ship::kShipStateValues);
    r.last_ship = ship::ship_state_of(d);
  }
  return r;
}

void write_result(CheckpointOut& out, const VehicleResult& r) {
  out.text("reason", std::string(end_reason_name(r.reason)));
  out.text("message", r.message);
  out.integer("steps", r.steps);
  write_sample(out, "result.last", r.last);
  write_sample(out, "result.landing", r.landing);
  write_approach(out, r.approach);
}

VehicleResult read_result(CheckpointIn& in, int vehicle) {
  VehicleResult r;
  r.vehicle = vehicle;
  r.reason = end_reason(in.text("reason"));
  r.message = in.text("message");
  r.steps = in.integer("steps");
  r.last = read_sample(in, "result.last");
  r.landing = read_sample(in, "result.landing");
  r.approach = read_approach(in);
  return r;
}

}  // namespace

void write_recorder_checkpoint(const std::string& path, const RecorderCheckpoint& c) {
  CheckpointOut out(path);
  out.integer("boundary", c.boundary);
  out.integer("files", static_cast<long long>(c.file_bytes.size()));
  for (const auto& [name, bytes] : c.file_bytes) {
    out.text("file", name);
    out.integer("bytes", bytes);
  }
  out.integer("ship_last", c.ship_last);
  out.integer("recorded_messages", c.recorded_messages);
  out.integer("vehicles", static_cast<long long>(c.vehicles.size()));
  for (const auto& v : c.vehicles) {
    out.integer("vehicle", v.vehicle);
    out.integer("next", v.next);
    out.integer("topics", static_cast<long long>(v.last_step.size()));
    for (const auto& [topic, step] : v.last_step) {
      out.text("topic", topic);
      out.integer("last_step", step);
    }
    out.integer("finished", v.finished);
    if (v.finished) write_result(out, v.result);
    else write_recording(out, v.recording);
  }
  out.commit();
}

RecorderCheckpoint read_recorder_checkpoint(const std::string& path) {
  CheckpointIn in(path);
  RecorderCheckpoint c;
  c.boundary = in.integer("boundary");
  for (long long n = in.integer("files"), i = 0; i < n; ++i) {
    const std::string name = in.text("file");
    c.file_bytes[name] = in.integer("bytes");
  }
  c.ship_last = in.integer("ship_last");
  c.recorded_messages = in.integer("recorded_messages");
  for (long long n = in.integer("vehicles"), i = 0; i < n; ++i) {
    RecorderVehicleCheckpoint v;
    v.vehicle = static_cast<int>(in.integer("vehicle"));
    v.next = in.integer("next");
    for (long long m = in.integer("topics"), j = 0; j < m; ++j) {
      const std::string topic = in.text("topic");
      v.last_step[topic] = in.integer("last_step");
    }
    v.finished = in.integer("finished") != 0;
    if (v.finished) v.result = read_result(in, v.vehicle);
    else v.recording = read_recording(in);
    c.vehicles.push_back(v);
  }
  return c;
}

}  // namespace landsim::sim
