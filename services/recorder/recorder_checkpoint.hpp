#pragma once
// landsim-recorder's checkpoint (docs/runtime.md "Checkpoint and resume"): once the boundary K is sealed, the recorder
// waits until it has received everything before K — by the plant's state at K, every vehicle's frames before K
// joined (or its run ended and summed up), every control source's controls of the steps answered, the ship's states
// before K, and a "checkpointed" event of K from every other service (so their events before K are in: one writer,
// in order) — then writes the length of each of its files, its gap detection and each vehicle's recording
// (sim::RecorderCheckpoint). A resumed recorder cuts its files back to those lengths and appends.
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <vector>

#include "checkpoint.hpp"
#include "control_source.hpp"
#include "events.h"
#include "landsim/sim/recorder_checkpoint.hpp"
#include "vehicle_record.hpp"

namespace landsim::services {

class RecorderCheckpoints {
 public:
  RecorderCheckpoints(landsim::dds::Service& service, const sim::Scenario& s, std::string dir)
      : checkpoints_(service, true), s_(s), dir_(std::move(dir)) {
    for (auto role : run_topology(s).services())
      if (role != landsim::dds::Role::recorder && role != landsim::dds::Role::trajopt)
        others_.insert(landsim::dds::role_name(role));
    if (!checkpoints_.resuming()) return;
    resumed_ = sim::read_recorder_checkpoint(checkpoints_.state_file(checkpoints_.resume_folder()));
    for (const auto& [name, bytes] : resumed_.file_bytes)
      std::filesystem::resize_file(dir_ + name, static_cast<std::uintmax_t>(bytes));
  }
  bool resuming() const { return checkpoints_.resuming(); }
  // The messages of the topic recording a resumed recorder keeps; -1: a new recording.
  long long recorded_messages() const { return resuming() ? resumed_.recorded_messages : -1; }
  static std::string frames_file(int vehicle) { return "vehicle_" + std::to_string(vehicle) + ".csv"; }

  // The vehicles and the ship as at the checkpoint.
  void restore(std::map<unsigned, VehicleRecord>& vehicles, long& ship_last) const {
    if (!resuming()) return;
    ship_last = resumed_.ship_last;
    for (const auto& c : resumed_.vehicles) {
      auto it = vehicles.find(static_cast<unsigned>(c.vehicle));
      if (it == vehicles.end()) continue;
      VehicleRecord& r = it->second;
      r.next = c.next;
      r.last_step = c.last_step;
      r.finished = c.finished;
      if (!c.finished) {
        r.recording->restore(c.recording);
        continue;
      }
      r.result = c.result;
      landsim::msg::VehicleEnd e;
      e.vehicle(static_cast<unsigned>(c.vehicle));
      e.step(c.result.steps);
      e.t(c.result.last.t);
      e.reason(std::string(sim::end_reason_name(c.result.reason)));
      e.message(c.result.message.substr(0, 256));
      r.end = e;
    }
  }

  void heard(const landsim::msg::Event& e) {
    if (e.kind() == "checkpointed") answered_[static_cast<long>(e.step())].insert(e.text().to_string());
  }

  // Service::wait, writing the checkpoints asked for once everything before the boundary is in; flush() puts
  // every line and message taken into the files and returns how many messages the topic recording holds.
  bool wait(const std::function<bool()>& ready, const std::map<unsigned, VehicleRecord>& vehicles,
            const long& ship_last, const std::vector<std::string>& files, const std::function<long long()>& flush) {
    return checkpoints_.wait(
        ready, [&](long boundary) { return received(boundary, vehicles, ship_last); },
        [&](const std::string& folder, long boundary) {
          sim::RecorderCheckpoint c;
          c.recorded_messages = flush();
          c.boundary = boundary;
          c.ship_last = ship_last;
          for (const auto& name : files) c.file_bytes[name] = static_cast<long>(std::filesystem::file_size(dir_ + name));
          for (const auto& [id, r] : vehicles) {
            sim::RecorderVehicleCheckpoint v;
            v.vehicle = r.v->id;
            v.next = r.next;
            v.last_step = r.last_step;
            v.finished = r.finished;
            if (r.finished) v.result = r.result;
            else v.recording = r.recording->snapshot();
            c.vehicles.push_back(v);
          }
          sim::write_recorder_checkpoint(checkpoints_.state_file(folder), c);
          answered_.erase(answered_.begin(), answered_.upper_bound(boundary));
        });
  }

 private:
  bool received(long boundary, const std::map<unsigned, VehicleRecord>& vehicles, long ship_last) {
    for (const auto& role : others_)
      if (!answered_[boundary].count(role)) return false;
    if (s_.ship && ship_last < boundary - 1) return false;
    const sim::PlantCheckpoint& plant = checkpoints_.plant(boundary);
    for (const auto& [id, r] : vehicles) {
      const sim::PlantVehicleCheckpoint* v = plant.vehicle(r.v->id);
      if (!v) continue;
      if (v->done ? !r.finished : r.next < boundary) return false;
      for (auto source : {sim::ControlRole::kAutopilot, sim::ControlRole::kPilot}) {
        if (!serves(source, *r.v)) continue;
        const auto it = r.last_step.find("controls/" + std::string(sim::to_string(source)));
        if ((it == r.last_step.end() ? -1 : it->second) < v->last_answered_step()) return false;
      }
    }
    return true;
  }

  Checkpointing checkpoints_;
  const sim::Scenario& s_;
  std::string dir_;  // the run folder, with its "/"
  std::set<std::string> others_;  // the roles that answer each checkpoint before the recorder
  std::map<long, std::set<std::string>> answered_;  // by boundary
  sim::RecorderCheckpoint resumed_;
};

}  // namespace landsim::services
