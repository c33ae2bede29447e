#pragma once
// The recorder's state at checkpoint boundary K (docs/runtime.md "Checkpoint and resume"): how long each of its
// files was (a resumed recorder cuts them there and appends), how many messages its topic recording held, the last
// step seen of each topic (its gap detection), and per vehicle the next frame to join with its recording's state —
// or, for a vehicle whose run had ended, its result, which the resumed recorder publishes again.
#include <map>
#include <string>
#include <vector>

#include "landsim/sim/vehicle_recording.hpp"

namespace landsim::sim {

struct RecorderVehicleCheckpoint {
  int vehicle = 1;
  long next = 0;  // the next frame to join
  std::map<std::string, long> last_step;  // per topic
  bool finished = false;
  VehicleRecording::Snapshot recording;   // when not finished
  VehicleResult result;                   // when finished
};

struct RecorderCheckpoint {
  long boundary = 0;
  std::map<std::string, long> file_bytes;  // by file name in the run folder
  long ship_last = -1;
  long long recorded_messages = 0;  // the messages of recording.db (topic_recording.hpp) a resumed recorder keeps
  std::vector<RecorderVehicleCheckpoint> vehicles;
};

void write_recorder_checkpoint(const std::string& path, const RecorderCheckpoint& c);
RecorderCheckpoint read_recorder_checkpoint(const std::string& path);  // InputError naming file, line, field

}  // namespace landsim::sim
