#include "plant_service.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <mutex>

#include "landsim/airframe/touchdown.hpp"
#include "landsim/sim/vehicle_frame.hpp"
#include "messages.hpp"
#include "run_topology.hpp"

namespace landsim::services {
namespace {

std::optional<landsim::dds::BatchReader<landsim::msg::ShipState>> ship_reader(landsim::dds::Participant& p,
                                                                              const sim::Scenario& s) {
  if (run_topology(s).shape().moving_deck) return std::optional<landsim::dds::BatchReader<landsim::msg::ShipState>>(std::in_place, p);
  return std::nullopt;
}

}  // namespace

PlantService::PlantService(landsim::dds::Service& service, const sim::Scenario& s, const std::string& vehicles)
    : service_(service), s_(s), air_(service.participant()), controls_(service.participant()),
      states_(service.participant()), ends_(service.participant()), ship_(ship_reader(service.participant(), s)),
      progress_(service.participant()), checkpoints_(service, false) {
  for (const sim::Vehicle* v : served_vehicles(s, vehicles)) {
    VehicleRun r;
    r.v = v;
    r.plant = std::make_unique<airframe::Plant>(s.aircraft, s.config(*v), s.model, s.frame,
                                                s.atmosphere.density_model, s.stop_at_touchdown);
    r.arbiter = std::make_unique<sim::Arbiter>(*v);
    runs_.emplace(static_cast<unsigned>(v->id), std::move(r));
  }
}

int PlantService::run() {
  if (checkpoints_.resuming()) {  // every vehicle as at the checkpoint: started, its state not yet published
    const std::string file = checkpoints_.plant_file(checkpoints_.resume_folder());
    restore(runs_, sim::read_plant_checkpoint(file), file);
  }
  service_.announce_ready(run_topology(s_));
  start();
  const auto at_boundary = [&](long boundary) { return services::at_boundary(runs_, boundary); };
  const auto write_checkpoint = [&](const std::string& folder, long boundary) {
    sim::write_plant_checkpoint(checkpoints_.state_file(folder), checkpoint_of(runs_, boundary));
  };
  // Each turn on the arrival of the inputs that make it (Participant::serve: no wake-up of this thread a hop).
  checkpoints_.serve([this] { return work(); }, at_boundary, write_checkpoint, [this] { return turn(); }, true);
  service_.wait([] { return false; });  // stay until the run stops: the samples must be acknowledged
  return service_.exit_code();
}

void PlantService::start() {
  for (auto& [id, r] : runs_) {  // the trim points, for the air at them (step −1)
    if (r.started) continue;  // resumed
    if (const auto point = sim::trim_point(*r.v)) {
      auto m = state_message(id, -1, 0.0, State::Zero(), Controls::Zero(), "");
      m.x()[kXg] = point->x(), m.x()[kYg] = point->y(), m.x()[kZg] = point->z();
      states_.write(m);
    } else {
      const sim::InitialCondition c = sim::initial_condition(s_, *r.v, {});
      r.x = c.x, r.flown = c.u, r.started = true;
    }
  }
}

void PlantService::end(VehicleRun& r, long step, double t, sim::EndReason reason, const std::string& message) {
  landsim::msg::VehicleEnd e;
  e.vehicle(static_cast<unsigned>(r.v->id));
  e.step(step);
  e.t(t);
  e.reason(std::string(sim::end_reason_name(reason)));
  e.message(message.substr(0, 256));
  ends_.write(e);
  if (!message.empty()) service_.event(e.vehicle(), step, t, "diverged", message);
  r.done = true;
  r.end.end_step = step, r.end.end_t = t, r.end.end_reason = reason, r.end.end_message = message;
}

void PlantService::publish(VehicleRun& r, long step, double t, bool touchdown) {
  auto m = state_message(static_cast<unsigned>(r.v->id), step, t, r.x, r.flown, std::string(sim::to_string(r.engaged)));
  const auto d = sim::derive(s_, *r.v, r.x, r.flown, {});
  m.gear_height(d.gear_height);
  m.climb_rate(d.climb_rate);
  m.touchdown(touchdown);
  states_.write(m);
}

// Frame k's inputs: air and the engaged source's controls of step k, and on a moving deck the ship's state of k.
bool PlantService::has_inputs(const VehicleRun& r) const {
  return r.inputs.complete(r.k) && (!sim::moving_deck(s_, *r.v) || ships_.count(r.k));
}

// Something to do: a vehicle to start, a granted state to publish, or the published vehicles with their inputs — all
// of them, so that their next states go out in one batch (issue 14: flying the autopilot's vehicles when its controls
// came and the pilot's when his did sent two state batches a frame, and twice the samples downstream; a vehicle's
// inputs depend on no other vehicle's state, so waiting for all stalls nothing). Only the engaged source's controls of
// the step the vehicle is at are taken.
bool PlantService::work() {
  for (auto& a : air_.pending())
    if (auto it = runs_.find(a.vehicle()); it != runs_.end()) it->second.inputs.put(a.step(), a);
  for (auto& c : controls_.pending())
    if (auto it = runs_.find(c.vehicle()); it != runs_.end() && it->second.published && c.step() == it->second.k &&
                                           c.source().to_string() == sim::to_string(it->second.engaged))
      it->second.inputs.put(c.step(), c);
  air_.pending().clear();
  controls_.pending().clear();
  if (ship_) {
    for (auto& m : ship_->pending()) ships_[m.step()] = m;
    ship_->pending().clear();
  }
  bool flyable = false, all_flyable = true;
  for (auto& [id, r] : runs_) {
    if (r.done) continue;
    if ((!r.started && r.inputs.has<landsim::msg::AirData>(-1)) || (r.started && !r.published && service_.granted() >= r.k))
      return true;
    if (r.published && has_inputs(r)) flyable = true;
    else if (r.published) all_flyable = false;
  }
  return (flyable && all_flyable) || progress_.overdue(runs_);
}

bool PlantService::turn() {
  bool all_done = true;
  for (auto& [id, r] : runs_) {
    if (r.done) continue;
    all_done = false;
    turn(id, r);
  }
  long granted;
  {
    std::lock_guard<std::mutex> lock(service_.participant().mutex());
    granted = service_.granted();
    long oldest = std::numeric_limits<long>::max();  // the ship's states no running vehicle needs any more
    for (auto& [id, r] : runs_)
      if (!r.done) oldest = std::min(oldest, r.k);
    ships_.erase(ships_.begin(), ships_.lower_bound(oldest));
  }
  progress_.after_turn(runs_, granted);
  return !all_done;
}

void PlantService::open_frame(unsigned id, VehicleRun& r) {
  const double t = static_cast<double>(r.k) * s_.frame;
  r.engaged = r.arbiter->decide(t, airframe::main_gear_height(r.x, s_.aircraft), r.mode);
  if (r.arbiter->took_over_at(t)) service_.event(id, r.k, t, "takeover", "the pilot flies");
  r.published = true;
  publish(r, r.k, t, false);
}

void PlantService::turn(unsigned id, VehicleRun& r) {
  landsim::msg::AirData a;
  landsim::msg::Controls c;
  std::optional<ship::ShipState> deck;
  bool inputs;
  long granted;  // the grant's step_max (−1: not started)
  {
    std::lock_guard<std::mutex> lock(service_.participant().mutex());
    if (!r.started && r.inputs.has<landsim::msg::AirData>(-1)) {
      const sim::InitialCondition ic = sim::initial_condition(s_, *r.v, air_of(r.inputs.at<landsim::msg::AirData>(-1)));
      r.x = ic.x, r.flown = ic.u, r.started = true;
      r.inputs.erase_before(0);
    }
    granted = r.started ? service_.granted() : -1;
    inputs = r.published && has_inputs(r);
    if (inputs) {
      a = r.inputs.at<landsim::msg::AirData>(r.k);
      c = r.inputs.at<landsim::msg::Controls>(r.k);
      r.inputs.erase_before(r.k + 1);
      if (sim::moving_deck(s_, *r.v)) deck = ship_of(ships_.at(r.k));
    }
  }
  const double t = static_cast<double>(r.k) * s_.frame;
  if (!r.published) {
    if (granted >= r.k) open_frame(id, r);
    return;  // its inputs come later
  }
  if (!inputs) return;
  const Controls u = controls_of(c);
  r.mode = sim::autoland_mode(c.mode().to_string());
  const sim::FrameOutcome out = sim::fly_frame(s_, *r.v, *r.plant, r.k, r.x, u, air_of(a), deck);
  if (out.end && *out.end != sim::EndReason::kTouchdown) {
    end(r, r.k, t, *out.end, out.message);
    return;
  }
  r.flown = u;
  ++r.k;
  r.published = false;
  if (out.end) {  // the touchdown state inside the frame, with the frame's controls and source
    publish(r, r.k, out.t, true);
    end(r, r.k, out.t, sim::EndReason::kTouchdown, "");
  } else if (granted >= r.k) {
    open_frame(id, r);  // in the same turn: its state goes out in this turn's batch
  }
}

}  // namespace landsim::services
