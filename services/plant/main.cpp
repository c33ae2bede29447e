// landsim-plant (docs/specification.md §1, docs/architecture.md "Processes and data flow" steps 1 and 4): one or
// several vehicles. Trims each in the air the atmosphere gives at its trim point (VehicleState and AirData of step −1);
// publishes VehicleState(i, k) when step k is granted, with the controls flown over frame k − 1 and the source that
// flies frame k (the arbitration of docs/specification.md §13's takeover, sim::Arbiter); with AirData(i, k) and that
// source's Controls(i, k) flies frame k (sim::fly_frame, as the in-process runner does).
#include <spdlog/spdlog.h>

#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "checkpoint.hpp"
#include "landsim/airframe/touchdown.hpp"
#include "landsim/sim/vehicle_frame.hpp"
#include "messages.hpp"
#include "progress_report.hpp"
#include "run_topology.hpp"
#include "vehicle_run.hpp"

using namespace landsim;

using services::VehicleRun;

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "plant");
  const sim::Scenario s = sim::load_scenario(options.scenario);
  landsim::dds::Service service(options);
  landsim::dds::BatchReader<landsim::msg::AirData> air(service.participant());
  landsim::dds::BatchReader<landsim::msg::Controls> controls(service.participant());
  landsim::dds::BatchWriter<landsim::msg::VehicleState> states(service.participant());
  landsim::dds::Writer<landsim::msg::VehicleEnd> ends(service.participant());
  // A deck landing in a seaway (issue 17): the ship's state of each step, for the deck's surface over the frame.
  const bool moving_deck = services::run_topology(s).shape().moving_deck;
  std::optional<landsim::dds::BatchReader<landsim::msg::ShipState>> ship;
  if (moving_deck) ship.emplace(service.participant());
  std::map<long, landsim::msg::ShipState> ships;  // by step
  services::ProgressReport progress(service.participant());
  std::map<unsigned, VehicleRun> runs;
  for (const sim::Vehicle* v : services::served_vehicles(s, options.vehicles)) {
    VehicleRun r;
    r.v = v;
    r.plant = std::make_unique<airframe::Plant>(s.aircraft, s.config(*v), s.model, s.frame,
                                                s.atmosphere.density_model, s.stop_at_touchdown);
    r.arbiter = std::make_unique<sim::Arbiter>(*v);
    runs.emplace(static_cast<unsigned>(v->id), std::move(r));
  }
  services::Checkpointing checkpoints(service, false);
  if (checkpoints.resuming()) {  // every vehicle as at the checkpoint: started, its state not yet published
    const std::string file = checkpoints.plant_file(checkpoints.resume_folder());
    services::restore(runs, sim::read_plant_checkpoint(file), file);
  }
  service.announce_ready(services::run_topology(s));
  for (auto& [id, r] : runs) {  // the trim points, for the air at them (step −1)
    if (r.started) continue;  // resumed
    if (const auto point = sim::trim_point(*r.v)) {
      auto m = services::state_message(id, -1, 0.0, State::Zero(), Controls::Zero(), "");
      m.x()[kXg] = point->x(), m.x()[kYg] = point->y(), m.x()[kZg] = point->z();
      states.write(m);
    } else {
      const sim::InitialCondition c = sim::initial_condition(s, *r.v, {});
      r.x = c.x, r.flown = c.u, r.started = true;
    }
  }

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
    r.end.end_step = step, r.end.end_t = t, r.end.end_reason = reason, r.end.end_message = message;
  };
  const auto publish = [&](VehicleRun& r, long step, double t, bool touchdown) {
    auto m = services::state_message(static_cast<unsigned>(r.v->id), step, t, r.x, r.flown,
                                     std::string(sim::to_string(r.engaged)));
    const auto d = sim::derive(s, *r.v, r.x, r.flown, {});
    m.gear_height(d.gear_height);
    m.climb_rate(d.climb_rate);
    m.touchdown(touchdown);
    states.write(m);
  };
  // Frame k's inputs: air and the engaged source's controls of step k, and on a moving deck the ship's state of k.
  const auto has_inputs = [&](const VehicleRun& r) {
    return r.inputs.complete(r.k) && (!sim::moving_deck(s, *r.v) || ships.count(r.k));
  };
  // Something to do: a vehicle to start, a granted state to publish, or the published vehicles with their inputs —
  // all of them, so that their next states go out in one batch (issue 14: flying the autopilot's vehicles when its
  // controls came and the pilot's when his did sent two state batches a frame, and twice the samples downstream; a
  // vehicle's inputs depend on no other vehicle's state, so waiting for all stalls nothing). Only the engaged
  // source's controls of the step the vehicle is at are taken.
  const auto work = [&] {
    for (auto& a : air.pending())
      if (auto it = runs.find(a.vehicle()); it != runs.end()) it->second.inputs.put(a.step(), a);
    for (auto& c : controls.pending())
      if (auto it = runs.find(c.vehicle()); it != runs.end() && it->second.published && c.step() == it->second.k &&
                                            c.source().to_string() == sim::to_string(it->second.engaged))
        it->second.inputs.put(c.step(), c);
    air.pending().clear();
    controls.pending().clear();
    if (ship) {
      for (auto& m : ship->pending()) ships[m.step()] = m;
      ship->pending().clear();
    }
    bool flyable = false, all_flyable = true;
    for (auto& [id, r] : runs) {
      if (r.done) continue;
      if ((!r.started && r.inputs.has<landsim::msg::AirData>(-1)) || (r.started && !r.published && service.granted() >= r.k))
        return true;
      if (r.published && has_inputs(r)) flyable = true;
      else if (r.published) all_flyable = false;
    }
    return (flyable && all_flyable) || progress.overdue(runs);
  };
  bool all_done = false;
  const auto at_boundary = [&](long boundary) { return services::at_boundary(runs, boundary); };
  const auto write_checkpoint = [&](const std::string& folder, long boundary) {
    sim::write_plant_checkpoint(checkpoints.state_file(folder), services::checkpoint_of(runs, boundary));
  };
  // Each turn on the arrival of the inputs that make it (Participant::serve: no wake-up of this thread a hop).
  checkpoints.serve(work, at_boundary, write_checkpoint, [&] {
    all_done = true;
    for (auto& [id, r] : runs) {
      if (r.done) continue;
      all_done = false;
      landsim::msg::AirData a;
      landsim::msg::Controls c;
      std::optional<ship::ShipState> deck;
      bool inputs;
      long granted;  // the grant's step_max (−1: not started)
      {
        std::lock_guard<std::mutex> lock(service.participant().mutex());
        if (!r.started && r.inputs.has<landsim::msg::AirData>(-1)) {
          const sim::InitialCondition ic = sim::initial_condition(s, *r.v, services::air_of(r.inputs.at<landsim::msg::AirData>(-1)));
          r.x = ic.x, r.flown = ic.u, r.started = true;
          r.inputs.erase_before(0);
        }
        granted = r.started ? service.granted() : -1;
        inputs = r.published && has_inputs(r);
        if (inputs) {
          a = r.inputs.at<landsim::msg::AirData>(r.k);
          c = r.inputs.at<landsim::msg::Controls>(r.k);
          r.inputs.erase_before(r.k + 1);
          if (sim::moving_deck(s, *r.v)) deck = services::ship_of(ships.at(r.k));
        }
      }
      // Step k granted: who flies frame k (docs/specification.md §13's arbitration), and state k out.
      const auto open_frame = [&] {
        const double t = static_cast<double>(r.k) * s.frame;
        r.engaged = r.arbiter->decide(t, airframe::main_gear_height(r.x, s.aircraft), r.mode);
        if (r.arbiter->took_over_at(t)) service.event(id, r.k, t, "takeover", "the pilot flies");
        r.published = true;
        publish(r, r.k, t, false);
      };
      const double t = static_cast<double>(r.k) * s.frame;
      if (!r.published) {
        if (granted >= r.k) open_frame();
        continue;  // its inputs come later
      }
      if (!inputs) continue;
      const Controls u = services::controls_of(c);
      r.mode = sim::autoland_mode(c.mode().to_string());
      const sim::FrameOutcome out = sim::fly_frame(s, *r.v, *r.plant, r.k, r.x, u, services::air_of(a), deck);
      if (out.end && *out.end != sim::EndReason::kTouchdown) {
        end(r, r.k, t, *out.end, out.message);
        continue;
      }
      r.flown = u;
      ++r.k;
      r.published = false;
      if (out.end) {  // the touchdown state inside the frame, with the frame's controls and source
        publish(r, r.k, out.t, true);
        end(r, r.k, out.t, sim::EndReason::kTouchdown, "");
      } else if (granted >= r.k) {
        open_frame();  // in the same turn: its state goes out in this turn's batch
      }
    }
    long granted;
    {
      std::lock_guard<std::mutex> lock(service.participant().mutex());
      granted = service.granted();
      long oldest = std::numeric_limits<long>::max();  // the ship's states no running vehicle needs any more
      for (auto& [id, r] : runs)
        if (!r.done) oldest = std::min(oldest, r.k);
      ships.erase(ships.begin(), ships.lower_bound(oldest));
    }
    progress.after_turn(runs, granted);
    return !all_done;
  }, true);
  service.wait([] { return false; });  // stay until the run stops: the samples must be acknowledged
  return service.exit_code();
} catch (const std::exception& e) {
  spdlog::error("landsim-plant: {}", e.what());
  return 1;
}
