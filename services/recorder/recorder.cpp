#include "recorder.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <mutex>

#include "landsim/sim/csv_row.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"
#include "messages.hpp"
#include "service_scenario.hpp"

namespace landsim::services {

using landsim::dds::BatchOf;

Recorder::Recorder(landsim::dds::Service& service, const sim::Scenario& s, const std::string& out)
    : service_(service), s_(s), p_(service.participant()), dir_(out + "/"), checkpoints_(service, s, dir_),
      append_(checkpoints_.resuming()), recording_(dir_, checkpoints_.recorded_messages()),
      states_(p_, recording_.tap<msg::VehicleState, BatchOf<msg::VehicleState>::type>()),
      air_(p_, recording_.tap<msg::AirData, BatchOf<msg::AirData>::type>()),
      controls_(p_, recording_.tap<msg::Controls, BatchOf<msg::Controls>::type>()),
      ends_(p_, recording_.tap<msg::VehicleEnd>()),
      ship_(p_, recording_.tap<msg::ShipState, BatchOf<msg::ShipState>::type>()),
      events_(p_, recording_.tap<msg::Event>()), summary_(p_), config_(p_, recording_.tap<msg::RunConfig>()),
      state_csv_(dir_ + "vehicle_state.csv",
                 "vehicle,step,t,Vx1,Vy1,Vz1,wx1,wy1,wz1,psi,theta,gamma,Xg,Yg,Zg,gear_height,climb_rate,touchdown,"
                 "dT_flown,dB_flown,dH_flown,dA_flown,engaged", append_),
      air_csv_(dir_ + "air_data.csv", "vehicle,step,t,wind_x,wind_y,wind_z,density", append_),
      controls_csv_(dir_ + "controls.csv", "vehicle,step,t,dT,dB,dH,dA,source,engaged,mode", append_),
      end_csv_(dir_ + "vehicle_end.csv", "vehicle,step,t,reason,message", append_),
      ship_csv_(dir_ + "ship_state.csv",
                "step,t,x,y,z,vx,vy,vz,course,approach_heading,heave,pitch,roll,heave_rate,pitch_rate,roll_rate,"
                "deck_height,deck_climb_rate", append_),
      event_csv_(dir_ + "events.csv", "vehicle,step,t,source,kind,text", append_) {
  p_.poll_every(std::chrono::milliseconds(5));  // outside the lockstep: the samples in batches, not a wake-up each
  const landsim::dds::RunShape shape = run_topology(s).shape();
  if (shape.anthropocentric)
    requests_.emplace(p_, recording_.tap<msg::OptimizationRequest>()), replies_.emplace(p_, recording_.tap<msg::OptimizationReply>());
  if (shape.hosts) logs_.emplace(p_, recording_.tap<msg::ServiceLog>());
  {
    std::lock_guard<std::mutex> lock(p_.mutex());  // the service's reader of grants: none comes before ready
    service.grants().tap(recording_.tap<msg::StepGrant>());
  }
  for (const auto& v : s.vehicles) {
    VehicleRecord r;
    r.v = &v;
    r.frames = std::make_unique<sim::CsvWriter>(dir_ + RecorderCheckpoints::frames_file(v.id), false, append_);
    r.recording = std::make_unique<sim::VehicleRecording>(s, v, [frames = r.frames.get()](const sim::Sample& x) {
      frames->write(x);
    });
    vehicles_.emplace(static_cast<unsigned>(v.id), std::move(r));
  }
  for (RawCsv* f : {&state_csv_, &air_csv_, &controls_csv_, &end_csv_, &ship_csv_, &event_csv_})
    files_.push_back(std::filesystem::path(f->path()).filename());
  for (auto& [id, r] : vehicles_) files_.push_back(RecorderCheckpoints::frames_file(r.v->id));
}

int Recorder::run() {
  checkpoints_.restore(vehicles_, ship_last_);
  service_.announce_ready(run_topology(s_));
  for (auto& [id, r] : vehicles_)  // those whose run ended before the checkpoint resumed from
    if (r.finished) publish(summary_message(r));
  while (checkpoints_.wait([this] { return take(); }, vehicles_, ship_last_, files_, [this] { return flush(); })) {
    write_raw();
    // Join frames in order: state k + air k + the engaged source's controls k (and the ship at k for a deck
    // landing); the touchdown state with the frame before's inputs.
    for (auto& [id, r] : vehicles_) join_frames(r);
    forget_old_ships();
    flush();
    announce_when_recorded();
  }
  finish();
  return service_.exit_code();
}

bool Recorder::take() {
  st_.swap(states_.pending());
  ai_.swap(air_.pending());
  co_.swap(controls_.pending());
  en_.swap(ends_.pending());
  sh_.swap(ship_.pending());
  ev_.swap(events_.pending());
  config_.pending().clear();  // in the recording only
  if (requests_) requests_->pending().clear(), replies_->pending().clear();
  if (logs_) logs_->pending().clear();
  const bool recorded = recording_.take();
  return recorded || !(st_.empty() && ai_.empty() && co_.empty() && en_.empty() && sh_.empty() && ev_.empty());
}

void Recorder::write_raw() {
  write_states();
  write_air();
  write_controls();
  write_ends();
  write_ships();
  for (auto& m : ev_) {
    checkpoints_.heard(m);
    write_event(m);
  }
  st_.clear(), ai_.clear(), co_.clear(), en_.clear(), sh_.clear(), ev_.clear();
}

void Recorder::write_states() {
  for (auto& m : st_) {
    sim::CsvRow row;
    row.number(m.vehicle()).number(m.step()).number(m.t());
    for (double x : m.x()) row.number(x);
    row.number(m.gear_height()).number(m.climb_rate()).number(m.touchdown() ? 1 : 0);
    for (double u : m.u()) row.number(u);
    state_csv_.line(row.text(or_none(m.engaged())));
    if (auto it = vehicles_.find(m.vehicle()); it != vehicles_.end() && m.step() >= 0) {  // −1: the trim point
      gap(it->second, "vehicle_state", m.step());
      it->second.states[m.step()] = m;
    }
  }
}

void Recorder::write_air() {
  for (auto& m : ai_) {
    sim::CsvRow row;
    row.number(m.vehicle()).number(m.step()).number(m.t());
    for (double w : m.wind()) row.number(w);
    air_csv_.line(row.number(m.density()));
    if (auto it = vehicles_.find(m.vehicle()); it != vehicles_.end() && m.step() >= 0) {
      gap(it->second, "air_data", m.step());
      it->second.air[m.step()] = m;
    }
  }
}

void Recorder::write_controls() {
  for (auto& m : co_) {
    sim::CsvRow row;
    row.number(m.vehicle()).number(m.step()).number(m.t());
    for (double u : m.u()) row.number(u);
    controls_csv_.line(row.text(m.source().c_str()).number(m.engaged() ? 1 : 0).text(or_none(m.mode())));
    if (auto it = vehicles_.find(m.vehicle()); it != vehicles_.end()) {
      gap(it->second, "controls/" + m.source().to_string(), m.step());
      if (m.step() >= 0) it->second.controls[m.source().to_string()][m.step()] = m;
    }
  }
}

void Recorder::write_ends() {
  for (auto& m : en_) {
    end_csv_.line("%u,%lld,%.17g,%s,\"%s\"", m.vehicle(), static_cast<long long>(m.step()), m.t(), m.reason().c_str(),
                  m.message().c_str());
    if (auto it = vehicles_.find(m.vehicle()); it != vehicles_.end()) it->second.end = m;
  }
}

void Recorder::write_ships() {
  for (auto& m : sh_) {
    if (m.step() != ship_last_ + 1)
      spdlog::warn("landsim-recorder: sequence gap in ship_state: {} after {}", m.step(), ship_last_);
    ship_last_ = m.step();
    ships_[m.step()] = ship_of(m);
    sim::CsvRow row;
    row.number(m.step()).number(m.t());
    for (double c : m.touchdown_point()) row.number(c);
    for (double v : m.velocity()) row.number(v);
    row.number(m.course()).number(m.approach_heading());
    for (double d : {m.heave(), m.pitch(), m.roll(), m.heave_rate(), m.pitch_rate(), m.roll_rate(), m.deck_height(),
                     m.deck_climb_rate()})
      row.number(d);
    ship_csv_.line(row);
  }
}

void Recorder::write_event(const landsim::msg::Event& m) {
  event_csv_.line("%u,%lld,%.17g,%s,%s,\"%s\"", m.vehicle(), static_cast<long long>(m.step()), m.t(),
                  m.source().c_str(), m.kind().c_str(), m.text().c_str());
}

void Recorder::join_frames(VehicleRecord& r) {
  while (!r.finished) {
    auto st_it = r.states.find(r.next);
    if (st_it != r.states.end()) {
      const bool touchdown = st_it->second.touchdown();
      const long inputs = touchdown ? r.next - 1 : r.next;
      auto& engaged = r.controls[st_it->second.engaged().to_string()];
      if (!r.air.count(inputs) || !engaged.count(inputs)) break;
      if (r.v->lands_on_deck() && !ships_.count(inputs)) break;
      const atmosphere::AirData a = air_of(r.air.at(inputs));
      const Controls u = controls_of(engaged.at(inputs));
      const State x = state_of(st_it->second);
      const auto ship_at = ships_.find(inputs);
      r.recording->frame(sim::make_sample(r.v->id, r.next, st_it->second.t(), x, u, a, sim::derive(s_, *r.v, x, u, a)),
                         ship_at == ships_.end() ? std::nullopt : std::optional(ship_at->second));
      r.states.erase(r.next);
      // Frame k's inputs stay until k + 1 is joined (a touchdown state inside frame k + 1 needs them).
      r.air.erase(inputs - 1);
      for (auto& [source, by_step] : r.controls) by_step.erase(by_step.begin(), by_step.lower_bound(inputs));
      ++r.next;
      continue;  // every frame whose parts are in, not one a batch
    }
    // The vehicle's last frame is joined: the end (which may arrive before or after it) closes the file.
    if (!(r.end && r.recording->last() && r.next > r.end->step())) break;
    r.finished = true;
    r.result = r.recording->finish(sim::end_reason(r.end->reason().to_string()), r.end->message().to_string());
    publish(summary_message(r));
  }
}

// The ship's states no vehicle will join any more (a touchdown state joins with the step before's).
void Recorder::forget_old_ships() {
  long oldest = std::numeric_limits<long>::max();
  for (auto& [id, r] : vehicles_)
    if (!r.finished) oldest = std::min(oldest, r.next - 1);
  ships_.erase(ships_.begin(), ships_.lower_bound(oldest));
}

// Once every vehicle's frames are written and the ship has reached the last step any vehicle flew through (it may
// run ahead inside the window): a vehicle's end step, or the one before for a touchdown, whose state inside frame k
// carries step k + 1 — the last grant may be k, and a ship paced at the grants (--realtime) then never reaches k + 1.
void Recorder::announce_when_recorded() {
  long last_end = 0;
  for (auto& [id, r] : vehicles_)
    if (r.end) last_end = std::max<long>(last_end, r.end->step() - (r.end->reason().to_string() == "touchdown" ? 1 : 0));
  const bool all_finished = std::all_of(vehicles_.begin(), vehicles_.end(), [](const auto& v) { return v.second.finished; });
  const bool ship_done = !s_.ship || ship_last_ >= last_end;
  if (!announced_ && all_finished && ship_done) {
    service_.event(0, -1, 0.0, "recorded", "every vehicle's frames are written");
    spdlog::info("landsim-recorder: every vehicle's frames are written (last step {})", last_end);
    announced_ = true;
  }
}

long long Recorder::flush() {
  for (RawCsv* f : {&state_csv_, &air_csv_, &controls_csv_, &end_csv_, &ship_csv_, &event_csv_}) f->flush();
  for (auto& [id, r] : vehicles_) r.frames->flush();
  return recording_.store();
}

void Recorder::gap(VehicleRecord& r, const std::string& topic, long step) {
  auto it = r.last_step.emplace(topic, -1).first;  // every topic starts at step 0: a missing start is a gap too
  if (step != it->second + 1) {
    const std::string text = topic + ": step " + std::to_string(step) + " after " + std::to_string(it->second);
    spdlog::warn("landsim-recorder: sequence gap, vehicle {}: {}", r.v->id, text);
    service_.event(static_cast<unsigned>(r.v->id), step, 0.0, "sequence_gap", text);
  }
  it->second = step;
}

void Recorder::publish(landsim::msg::Summary m) {
  {
    std::lock_guard<std::mutex> lock(p_.mutex());
    recording_.written(m);
  }
  summary_.write(m);
}

void Recorder::finish() {
  {
    std::lock_guard<std::mutex> lock(p_.mutex());
    // What came with the stop, its events too (the services' last words, this recorder's own "recorded"): so that
    // events.csv holds every event recording.db does.
    recording_.take();
    for (auto& m : events_.pending()) ev_.push_back(std::move(m));
    events_.pending().clear();
  }
  for (const auto& m : ev_) write_event(m);
  recording_.finish();
  for (RawCsv* f : {&state_csv_, &air_csv_, &controls_csv_, &end_csv_, &ship_csv_, &event_csv_}) f->close();
  for (auto& [id, r] : vehicles_) r.frames->close();
}

}  // namespace landsim::services
