#pragma once
// One vehicle in landsim-recorder: the samples waiting to be joined into frames, and its recording.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "landsim/sim/csv_writer.hpp"
#include "landsim/sim/vehicle_recording.hpp"
#include "run.h"
#include "service_scenario.hpp"
#include "summary_message.hpp"

namespace landsim::services {

struct VehicleRecord {
  const sim::Vehicle* v;
  std::unique_ptr<sim::CsvWriter> frames;
  std::map<long, landsim::msg::VehicleState> states;
  std::map<long, landsim::msg::AirData> air;
  std::map<std::string, std::map<long, landsim::msg::Controls>> controls;  // by source, by step
  long next = 0;                      // the next frame to join
  std::optional<landsim::msg::VehicleEnd> end;
  std::unique_ptr<sim::VehicleRecording> recording;  // the frames written, as the in-process runner's
  bool finished = false;
  sim::VehicleResult result;  // once finished
  std::map<std::string, long> last_step;  // per topic, for gap detection
};

// Its Summary, once finished (the figures of its result: summary_message.hpp).
inline landsim::msg::Summary summary_message(const VehicleRecord& r) {
  return summary_message(static_cast<unsigned>(r.v->id), r.v->name, r.result);
}

}  // namespace landsim::services
