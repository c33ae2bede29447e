// landsim-recorder (docs/architecture.md "Runs"): the run's data topics to CSV (keep-all, reliable), sequence gaps
// detected and reported, and per vehicle the joined frame file vehicle_<id>.csv — the same rows, bit for bit, that the
// in-process runner writes — and its Summary at the end; every topic of the run, as DDS carried it, into
// recording.db (topic_recorder.hpp).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "landsim/sim/csv_row.hpp"
#include "landsim/sim/csv_writer.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"
#include "landsim/sim/vehicle_recording.hpp"
#include "events.h"
#include "optimization.h"
#include "raw_csv.hpp"
#include "recorder_checkpoint.hpp"
#include "run.h"
#include "service_scenario.hpp"
#include "ship.h"
#include "topic_recorder.hpp"

using namespace landsim;

namespace {

using services::VehicleRecord, services::RawCsv, services::or_none;

// Records the run into the folder `out` until the run stops; a failed write throws sim::WriteError.
int record(landsim::dds::Service& service, const sim::Scenario& s, const std::string& out) {
  auto& p = service.participant();
  p.poll_every(std::chrono::milliseconds(5));  // outside the lockstep: the samples in batches, not a wake-up each
  const std::string dir = out + "/";
  services::RecorderCheckpoints checkpoints(service, s, dir);  // with --resume: every file cut back to the checkpoint
  const bool append = checkpoints.resuming();
  // Every reader taps the topic recording from its first sample on (the trim's air, the services' ready events).
  services::TopicRecorder recording(dir, checkpoints.recorded_messages());
  using landsim::dds::BatchReader, landsim::dds::Reader, landsim::dds::BatchOf;
  BatchReader<msg::VehicleState> states(p, recording.tap<msg::VehicleState, BatchOf<msg::VehicleState>::type>());
  BatchReader<msg::AirData> air(p, recording.tap<msg::AirData, BatchOf<msg::AirData>::type>());
  BatchReader<msg::Controls> controls(p, recording.tap<msg::Controls, BatchOf<msg::Controls>::type>());
  Reader<msg::VehicleEnd> ends(p, recording.tap<msg::VehicleEnd>());
  BatchReader<msg::ShipState> ship(p, recording.tap<msg::ShipState, BatchOf<msg::ShipState>::type>());
  Reader<msg::Event> events(p, recording.tap<msg::Event>());
  landsim::dds::Writer<msg::Summary> summary(p);
  // Read for the topic recording only (docs/recording.md): every topic of the run is in recording.db.
  const landsim::dds::RunShape shape = services::run_topology(s).shape();
  Reader<msg::RunConfig> config(p, recording.tap<msg::RunConfig>());
  std::optional<Reader<msg::OptimizationRequest>> requests;
  std::optional<Reader<msg::OptimizationReply>> replies;
  if (shape.anthropocentric)
    requests.emplace(p, recording.tap<msg::OptimizationRequest>()), replies.emplace(p, recording.tap<msg::OptimizationReply>());
  std::optional<Reader<msg::ServiceLog>> logs;
  if (shape.hosts) logs.emplace(p, recording.tap<msg::ServiceLog>());
  {
    std::lock_guard<std::mutex> lock(p.mutex());  // the service's reader of grants: none comes before ready
    service.grants().tap(recording.tap<msg::StepGrant>());
  }
  const auto publish = [&](msg::Summary& m) {
    {
      std::lock_guard<std::mutex> lock(p.mutex());
      recording.written(m);
    }
    summary.write(m);
  };
  RawCsv state_csv(dir + "vehicle_state.csv",
                   "vehicle,step,t,Vx1,Vy1,Vz1,wx1,wy1,wz1,psi,theta,gamma,Xg,Yg,Zg,gear_height,climb_rate,touchdown,"
                   "dT_flown,dB_flown,dH_flown,dA_flown,engaged", append);
  RawCsv air_csv(dir + "air_data.csv", "vehicle,step,t,wind_x,wind_y,wind_z,density", append);
  RawCsv controls_csv(dir + "controls.csv", "vehicle,step,t,dT,dB,dH,dA,source,engaged,mode", append);
  RawCsv end_csv(dir + "vehicle_end.csv", "vehicle,step,t,reason,message", append);
  RawCsv ship_csv(dir + "ship_state.csv", "step,t,x,y,z,vx,vy,vz,course,approach_heading,heave,pitch,roll,heave_rate,pitch_rate,roll_rate,deck_height,deck_climb_rate", append);
  RawCsv event_csv(dir + "events.csv", "vehicle,step,t,source,kind,text", append);
  std::map<unsigned, VehicleRecord> vehicles;
  for (const auto& v : s.vehicles) {
    VehicleRecord r;
    r.v = &v;
    r.frames = std::make_unique<sim::CsvWriter>(dir + services::RecorderCheckpoints::frames_file(v.id), false, append);
    r.recording = std::make_unique<sim::VehicleRecording>(s, v, [frames = r.frames.get()](const sim::Sample& x) {
      frames->write(x);
    });
    vehicles.emplace(static_cast<unsigned>(v.id), std::move(r));
  }
  long ship_last = -1;
  checkpoints.restore(vehicles, ship_last);
  service.announce_ready(services::run_topology(s));
  for (auto& [id, r] : vehicles)  // those whose run ended before the checkpoint resumed from
    if (r.finished) {
      auto m = services::summary_message(r);
      publish(m);
    }
  std::map<long, ship::ShipState> ships;  // by step: the deck's axes of a deck landing's frames
  const auto gap = [&](VehicleRecord& r, const std::string& topic, long step) {
    auto it = r.last_step.emplace(topic, -1).first;  // every topic starts at step 0: a missing start is a gap too
    if (step != it->second + 1) {
      const std::string text = topic + ": step " + std::to_string(step) + " after " + std::to_string(it->second);
      spdlog::warn("landsim-recorder: sequence gap, vehicle {}: {}", r.v->id, text);
      service.event(static_cast<unsigned>(r.v->id), step, 0.0, "sequence_gap", text);
    }
    it->second = step;
  };
  // Moves what has arrived into the per-vehicle stores (under the lock), writing the raw files.
  std::deque<landsim::msg::VehicleState> st;
  std::deque<landsim::msg::AirData> ai;
  std::deque<landsim::msg::Controls> co;
  std::deque<landsim::msg::VehicleEnd> en;
  std::deque<landsim::msg::ShipState> sh;
  std::deque<landsim::msg::Event> ev;
  const auto take = [&] {
    st.swap(states.pending());
    ai.swap(air.pending());
    co.swap(controls.pending());
    en.swap(ends.pending());
    sh.swap(ship.pending());
    ev.swap(events.pending());
    config.pending().clear();  // in the recording only
    if (requests) requests->pending().clear(), replies->pending().clear();
    if (logs) logs->pending().clear();
    const bool recorded = recording.take();
    return recorded || !(st.empty() && ai.empty() && co.empty() && en.empty() && sh.empty() && ev.empty());
  };
  const auto all_finished = [&] {
    for (auto& [id, r] : vehicles)
      if (!r.finished) return false;
    return true;
  };
  bool announced = false;
  std::vector<RawCsv*> raw{&state_csv, &air_csv, &controls_csv, &end_csv, &ship_csv, &event_csv};
  std::vector<std::string> files;  // by name in the run folder
  for (RawCsv* f : raw) files.push_back(std::filesystem::path(f->path()).filename());
  for (auto& [id, r] : vehicles) files.push_back(services::RecorderCheckpoints::frames_file(r.v->id));
  const auto flush = [&] {
    for (RawCsv* f : raw) f->flush();
    for (auto& [id, r] : vehicles) r.frames->flush();
    return recording.store();
  };
  const auto write_event = [&](const landsim::msg::Event& m) {
    event_csv.line("%u,%lld,%.17g,%s,%s,\"%s\"", m.vehicle(), static_cast<long long>(m.step()), m.t(),
                   m.source().c_str(), m.kind().c_str(), m.text().c_str());
  };
  while (checkpoints.wait(take, vehicles, ship_last, files, flush)) {
    for (auto& m : st) {
      sim::CsvRow row;
      row.number(m.vehicle()).number(m.step()).number(m.t());
      for (double x : m.x()) row.number(x);
      row.number(m.gear_height()).number(m.climb_rate()).number(m.touchdown() ? 1 : 0);
      for (double u : m.u()) row.number(u);
      state_csv.line(row.text(or_none(m.engaged())));
      if (auto it = vehicles.find(m.vehicle()); it != vehicles.end() && m.step() >= 0) {  // −1: the trim point
        gap(it->second, "vehicle_state", m.step());
        it->second.states[m.step()] = m;
      }
    }
    for (auto& m : ai) {
      sim::CsvRow row;
      row.number(m.vehicle()).number(m.step()).number(m.t());
      for (double w : m.wind()) row.number(w);
      air_csv.line(row.number(m.density()));
      if (auto it = vehicles.find(m.vehicle()); it != vehicles.end() && m.step() >= 0) {
        gap(it->second, "air_data", m.step());
        it->second.air[m.step()] = m;
      }
    }
    for (auto& m : co) {
      sim::CsvRow row;
      row.number(m.vehicle()).number(m.step()).number(m.t());
      for (double u : m.u()) row.number(u);
      controls_csv.line(row.text(m.source().c_str()).number(m.engaged() ? 1 : 0).text(or_none(m.mode())));
      if (auto it = vehicles.find(m.vehicle()); it != vehicles.end()) {
        gap(it->second, "controls/" + m.source().to_string(), m.step());
        if (m.step() >= 0) it->second.controls[m.source().to_string()][m.step()] = m;
      }
    }
    for (auto& m : en) {
      end_csv.line("%u,%lld,%.17g,%s,\"%s\"", m.vehicle(), static_cast<long long>(m.step()), m.t(), m.reason().c_str(),
                   m.message().c_str());
      if (auto it = vehicles.find(m.vehicle()); it != vehicles.end()) it->second.end = m;
    }
    for (auto& m : sh) {
      if (m.step() != ship_last + 1)
        spdlog::warn("landsim-recorder: sequence gap in ship_state: {} after {}", m.step(), ship_last);
      ship_last = m.step();
      ships[m.step()] = services::ship_of(m);
      sim::CsvRow row;
      row.number(m.step()).number(m.t());
      for (double c : m.touchdown_point()) row.number(c);
      for (double v : m.velocity()) row.number(v);
      row.number(m.course()).number(m.approach_heading());
      for (double d : {m.heave(), m.pitch(), m.roll(), m.heave_rate(), m.pitch_rate(), m.roll_rate(), m.deck_height(),
                       m.deck_climb_rate()})
        row.number(d);
      ship_csv.line(row);
    }
    for (auto& m : ev) {
      checkpoints.heard(m);
      write_event(m);
    }
    st.clear(), ai.clear(), co.clear(), en.clear(), sh.clear(), ev.clear();

    // Join frames in order: state k + air k + the engaged source's controls k (and the ship at k for a deck
    // landing); the touchdown state with the frame before's inputs.
    for (auto& [id, r] : vehicles) {
      while (!r.finished) {
        auto st_it = r.states.find(r.next);
        if (st_it != r.states.end()) {
          const bool touchdown = st_it->second.touchdown();
          const long inputs = touchdown ? r.next - 1 : r.next;
          auto& engaged = r.controls[st_it->second.engaged().to_string()];
          if (!r.air.count(inputs) || !engaged.count(inputs)) break;
          if (r.v->lands_on_deck() && !ships.count(inputs)) break;
          const atmosphere::AirData a = services::air_of(r.air.at(inputs));
          const Controls u = services::controls_of(engaged.at(inputs));
          const State x = services::state_of(st_it->second);
          const auto ship_at = ships.find(inputs);
          r.recording->frame(sim::make_sample(r.v->id, r.next, st_it->second.t(), x, u, a, sim::derive(s, *r.v, x, u, a)),
                             ship_at == ships.end() ? std::nullopt : std::optional(ship_at->second));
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
        auto m = services::summary_message(r);
        publish(m);
      }
    }
    // The ship's states no vehicle will join any more (a touchdown state joins with the step before's).
    long oldest = std::numeric_limits<long>::max();
    for (auto& [id, r] : vehicles)
      if (!r.finished) oldest = std::min(oldest, r.next - 1);
    ships.erase(ships.begin(), ships.lower_bound(oldest));
    // The ship has reached the last step any vehicle flew through (it may run ahead inside the window): a vehicle's
    // end step, or the one before for a touchdown, whose state inside frame k carries step k + 1 — the last grant
    // may be k, and a ship paced at the grants (--realtime) then never reaches k + 1.
    long last_end = 0;
    for (auto& [id, r] : vehicles)
      if (r.end) last_end = std::max<long>(last_end, r.end->step() - (r.end->reason().to_string() == "touchdown" ? 1 : 0));
    flush();
    const bool ship_done = !s.ship || ship_last >= last_end;
    if (!announced && all_finished() && ship_done) {
      service.event(0, -1, 0.0, "recorded", "every vehicle's frames are written");
      spdlog::info("landsim-recorder: every vehicle's frames are written (last step {})", last_end);
      announced = true;
    }
  }
  {
    std::lock_guard<std::mutex> lock(p.mutex());
    // What came with the stop, its events too (the services' last words, this recorder's own "recorded"): so that
    // events.csv holds every event recording.db does.
    recording.take();
    for (auto& m : events.pending()) ev.push_back(std::move(m));
    events.pending().clear();
  }
  for (const auto& m : ev) write_event(m);
  recording.finish();
  for (RawCsv* f : {&state_csv, &air_csv, &controls_csv, &end_csv, &ship_csv, &event_csv}) f->close();
  for (auto& [id, r] : vehicles) r.frames->close();
  return service.exit_code();
}

}  // namespace

int main(int argc, char** argv) try {
  const auto options = landsim::dds::parse_service_options(argc, argv, "recorder");
  if (options.out.empty()) throw std::runtime_error("--out is required");
  // A summary means a finished run (docs/runtime.md "The run folder"): never new frames beside an old one's.
  if (std::filesystem::exists(options.out + "/summary.json"))
    throw std::runtime_error("the run folder '" + options.out + "' holds a finished run (summary.json): give another " +
                             "--out, or remove that run's files (landsim run --force does)");
  const sim::Scenario s = sim::load_scenario(options.scenario);
  // A recorder started by hand may come before the orchestrator that makes the folder.
  std::filesystem::create_directories(options.out);
  landsim::dds::Service service(options);
  try {
    return record(service, s, options.out);
  } catch (const sim::WriteError& e) {
    // Issue 12: the run stops naming the file. The event reaches the orchestrator (which prints it) even when the
    // log, on the same full disk, cannot be written.
    spdlog::error("landsim-recorder: {}", e.what());
    service.event(0, -1, 0.0, "write_failed", e.what());
    service.events_reach_orchestrator(std::chrono::seconds(5));
    return 1;
  }
} catch (const std::exception& e) {
  spdlog::error("landsim-recorder: {}", e.what());
  return 1;
}
