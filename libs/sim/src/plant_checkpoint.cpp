#include "landsim/sim/plant_checkpoint.hpp"

#include "landsim/sim/checkpoint_file.hpp"
#include "landsim/sim/input_error.hpp"

namespace landsim::sim {

const PlantVehicleCheckpoint* PlantCheckpoint::vehicle(int id) const {
  for (const auto& v : vehicles)
    if (v.vehicle == id) return &v;
  return nullptr;
}

std::string checkpoint_folder(const std::string& run_folder, long boundary) {
  return run_folder + "/checkpoints/" + std::to_string(boundary);
}

void write_plant_checkpoint(const std::string& path, const PlantCheckpoint& c) {
  CheckpointOut out(path);
  out.integer("boundary", c.boundary);
  out.integer("vehicles", static_cast<long long>(c.vehicles.size()));
  for (const auto& v : c.vehicles) {
    out.integer("vehicle", v.vehicle);
    out.integer("step", v.step);
    out.numbers("x", v.x.data(), kStateSize);
    out.numbers("flown", v.flown.data(), kControlSize);
    out.text("mode", v.mode);
    out.text("engaged", std::string(to_string(v.engaged)));
    out.optional_number("takeover_time", v.takeover_time);
    out.integer("done", v.done);
    out.integer("end_step", v.end_step);
    out.number("end_t", v.end_t);
    out.text("end_reason", std::string(end_reason_name(v.end_reason)));
    out.text("end_message", v.end_message);
  }
  out.commit();
}

PlantCheckpoint read_plant_checkpoint(const std::string& path) {
  CheckpointIn in(path);
  PlantCheckpoint c;
  c.boundary = in.integer("boundary");
  const long long n = in.integer("vehicles");
  for (long long i = 0; i < n; ++i) {
    PlantVehicleCheckpoint v;
    v.vehicle = static_cast<int>(in.integer("vehicle"));
    v.step = in.integer("step");
    in.numbers("x", v.x.data(), kStateSize);
    in.numbers("flown", v.flown.data(), kControlSize);
    v.mode = in.text("mode");
    const std::string engaged = in.text("engaged");
    const auto role = control_role(engaged);
    if (!role) throw InputError(path, 0, "engaged", "no control source '" + engaged + "'");
    v.engaged = *role;
    v.takeover_time = in.optional_number("takeover_time");
    v.done = in.integer("done") != 0;
    v.end_step = in.integer("end_step");
    v.end_t = in.number("end_t");
    v.end_reason = end_reason(in.text("end_reason"));
    v.end_message = in.text("end_message");
    c.vehicles.push_back(v);
  }
  return c;
}

}  // namespace landsim::sim
