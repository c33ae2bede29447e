#pragma once
// landsim-recorder's work (docs/architecture.md "Runs"): the run's data topics to their raw CSV files (raw_csv.hpp),
// sequence gaps detected and reported, and per vehicle the joined frame file vehicle_<id>.csv — the same rows, bit for
// bit, that the in-process runner writes — and its Summary when it ends; every topic of the run, as DDS carried it,
// into recording.db (topic_recorder.hpp). One object a run; run() records until the run stops.
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "events.h"
#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/service.hpp"
#include "landsim/ship/ship.hpp"
#include "optimization.h"
#include "raw_csv.hpp"
#include "recorder_checkpoint.hpp"
#include "run.h"
#include "ship.h"
#include "topic_recorder.hpp"
#include "vehicle.h"
#include "vehicle_record.hpp"
#include "world.h"

namespace landsim::services {

class Recorder {
 public:
  // The files opened in `out` (with --resume: cut back to the checkpoint and appended to), the readers matched.
  Recorder(landsim::dds::Service& service, const sim::Scenario& s, const std::string& out);
  // Until the run stops; the process exit code. A failed write throws sim::WriteError.
  int run();

 private:
  bool take();  // under the lock: what has arrived, moved out of the readers
  void write_raw();  // the raw files of what was taken, and each sample to its vehicle's store
  void write_states();
  void write_air();
  void write_controls();
  void write_ends();
  void write_ships();
  void write_event(const landsim::msg::Event& m);
  void join_frames(VehicleRecord& r);  // every frame whose parts are in, in order; the end closes the vehicle
  void forget_old_ships();
  void announce_when_recorded();
  long long flush();  // every file, and the recording's messages stored: their count
  void gap(VehicleRecord& r, const std::string& topic, long step);
  void publish(landsim::msg::Summary m);
  void finish();

  landsim::dds::Service& service_;
  const sim::Scenario& s_;
  landsim::dds::Participant& p_;
  const std::string dir_;
  RecorderCheckpoints checkpoints_;  // with --resume: every file cut back to the checkpoint
  const bool append_;
  // Every reader taps the topic recording from its first sample on (the trim's air, the services' ready events).
  TopicRecorder recording_;
  landsim::dds::BatchReader<landsim::msg::VehicleState> states_;
  landsim::dds::BatchReader<landsim::msg::AirData> air_;
  landsim::dds::BatchReader<landsim::msg::Controls> controls_;
  landsim::dds::Reader<landsim::msg::VehicleEnd> ends_;
  landsim::dds::BatchReader<landsim::msg::ShipState> ship_;
  landsim::dds::Reader<landsim::msg::Event> events_;
  landsim::dds::Writer<landsim::msg::Summary> summary_;
  // Read for the topic recording only (docs/recording.md): every topic of the run is in recording.db.
  landsim::dds::Reader<landsim::msg::RunConfig> config_;
  std::optional<landsim::dds::Reader<landsim::msg::OptimizationRequest>> requests_;
  std::optional<landsim::dds::Reader<landsim::msg::OptimizationReply>> replies_;
  std::optional<landsim::dds::Reader<landsim::msg::ServiceLog>> logs_;
  RawCsv state_csv_, air_csv_, controls_csv_, end_csv_, ship_csv_, event_csv_;
  std::map<unsigned, VehicleRecord> vehicles_;
  long ship_last_ = -1;
  std::map<long, ship::ShipState> ships_;  // by step: the deck's axes of a deck landing's frames
  // What take() moved out of the readers, for write_raw().
  std::deque<landsim::msg::VehicleState> st_;
  std::deque<landsim::msg::AirData> ai_;
  std::deque<landsim::msg::Controls> co_;
  std::deque<landsim::msg::VehicleEnd> en_;
  std::deque<landsim::msg::ShipState> sh_;
  std::deque<landsim::msg::Event> ev_;
  std::vector<std::string> files_;  // by name in the run folder, for a checkpoint
  bool announced_ = false;
};

}  // namespace landsim::services
