// landsim-plant (SPEC §1, DESIGN data flow steps 1 and 4): one or several vehicles. Publishes VehicleState(i, k)
// when step k is granted; with AirData(i, k) and the engaged Controls(i, k) it checks the state (validity,
// end time) and integrates to k + 1 with the same Plant step as the in-process runner.
#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <memory>

#include "landsim/airframe/plant.hpp"
#include "service_scenario.hpp"

using namespace landsim;

namespace {

struct VehicleRun {
  const sim::Vehicle* v;
  std::unique_ptr<airframe::Plant> plant;
  State x;
  long k = 0;             // the step whose state was last published
  bool published = false; // state k is out
  bool done = false;
  std::map<long, landsim::msg::AirData> air;
  std::map<long, landsim::msg::Controls> controls;
  bool inputs_ready() const { return published && air.count(k) && controls.count(k); }
};

landsim::msg::VehicleState state_message(const sim::Scenario& s, const VehicleRun& r, double t, bool touchdown) {
  landsim::msg::VehicleState m;
  m.vehicle(static_cast<unsigned>(r.v->id));
  m.step(r.k);
  m.t(t);
  for (int i = 0; i < kStateSize; ++i) m.x()[i] = r.x[i];
  const auto d = sim::derive(s, *r.v, r.x, r.v->initial_controls, {});
  m.gear_height(d.gear_height);
  m.climb_rate(d.climb_rate);
  m.touchdown(touchdown);
  return m;
}

}  // namespace

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "plant");
  const sim::Scenario s = sim::load_scenario(options.scenario);
  landsim::dds::Service service(options);
  landsim::dds::Reader<landsim::msg::AirData> air(service.participant());
  landsim::dds::Reader<landsim::msg::Controls> controls(service.participant());
  landsim::dds::Writer<landsim::msg::VehicleState> states(service.participant());
  landsim::dds::Writer<landsim::msg::VehicleEnd> ends(service.participant());
  std::map<unsigned, VehicleRun> runs;
  for (const sim::Vehicle* v : services::served_vehicles(s, options.vehicles)) {
    VehicleRun r;
    r.v = v;
    r.plant = std::make_unique<airframe::Plant>(s.aircraft, s.config(*v), s.model, s.frame,
                                                s.atmosphere.density_model, s.stop_at_touchdown);
    r.x = v->initial_state;
    runs.emplace(static_cast<unsigned>(v->id), std::move(r));
  }
  service.announce_ready(services::run_topology(s));

  const long last_step = std::lround(s.end_time / s.frame);
  const auto end = [&](VehicleRun& r, long step, double t, sim::EndReason reason, const std::string& message) {
    landsim::msg::VehicleEnd e;
    e.vehicle(static_cast<unsigned>(r.v->id));
    e.step(step);
    e.t(t);
    e.reason(std::string(sim::end_reason_name(reason)));
    e.message(message.substr(0, 256));
    ends.write(e);
    if (!message.empty()) service.event(e.vehicle(), step, t, "diverged", message);
    r.done = true;
  };
  // Something to do: a granted state to publish, or a vehicle with its inputs.
  const auto work = [&] {
    for (auto& a : air.pending())
      if (auto it = runs.find(a.vehicle()); it != runs.end()) it->second.air[a.step()] = a;
    for (auto& c : controls.pending())
      if (auto it = runs.find(c.vehicle()); it != runs.end() && c.engaged()) it->second.controls[c.step()] = c;
    air.pending().clear();
    controls.pending().clear();
    for (auto& [id, r] : runs)
      if (!r.done && ((!r.published && service.granted() >= r.k) || r.inputs_ready())) return true;
    return false;
  };
  bool all_done = false;
  while (!all_done && service.wait(work)) {
    all_done = true;
    for (auto& [id, r] : runs) {
      if (r.done) continue;
      all_done = false;
      const double t = static_cast<double>(r.k) * s.frame;
      if (!r.published) {
        bool granted;
        {
          std::lock_guard<std::mutex> lock(service.participant().mutex());
          granted = service.granted() >= r.k;
        }
        if (!granted) continue;
        auto m = state_message(s, r, t, false);
        states.write(m);
        r.published = true;
      }
      if (!r.inputs_ready()) continue;
      const atmosphere::AirData a = services::air_of(r.air.at(r.k));
      const Controls u = services::controls_of(r.controls.at(r.k));
      r.air.erase(r.k);
      r.controls.erase(r.k);
      if (auto bad = sim::divergence(s, *r.v, t, r.k, r.x, u, a)) {
        end(r, r.k, t, sim::EndReason::kDiverged, *bad);
        continue;
      }
      if (r.k >= last_step) {
        end(r, r.k, t, sim::EndReason::kEndTime, "");
        continue;
      }
      const airframe::PlantStep next = r.plant->step(r.x, u, a.wind, t);
      r.x = next.x;
      ++r.k;
      if (next.touchdown) {
        auto m = state_message(s, r, next.t, true);
        states.write(m);
        end(r, r.k, next.t, sim::EndReason::kTouchdown, "");
        continue;
      }
      r.published = false;
    }
  }
  service.wait([] { return false; });  // stay until the run stops: the samples must be acknowledged
  return 0;
} catch (const std::exception& e) {
  spdlog::error("landsim-plant: {}", e.what());
  return 1;
}
