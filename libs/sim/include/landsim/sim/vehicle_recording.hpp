#pragma once
// One vehicle's recorded frames (docs/architecture.md "Runs"), what the in-process runner and landsim-recorder both do
// with a joined frame: every output_every-th one to the sink, and the vehicle's last one whatever its step;
// docs/specification.md §15 over the approach of the frames recorded, in the landing's axes (the deck's from the ship's
// state at the frame's inputs, carried on to a touchdown inside the frame); and the vehicle's result at its end.
#include <optional>
#include <string>

#include "landsim/sim/vehicle_result.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

namespace landsim::sim {

class VehicleRecording {
 public:
  VehicleRecording(const Scenario& s, const Vehicle& v, SampleSink sink);

  // The next frame, joined: its sample and the ship's state at the step of its inputs (with the scenario's ship).
  void frame(const Sample& sample, const std::optional<ship::ShipState>& ship);
  // The vehicle's run ends with the last frame given: it is recorded if it was not, and the result made.
  const VehicleResult& finish(EndReason reason, std::string message);
  const std::optional<Sample>& last() const { return last_; }

  // Its whole state between two frames, for a checkpoint (docs/runtime.md "Checkpoint and resume").
  struct Snapshot {
    ApproachMonitor::State monitor;
    std::optional<Sample> last;
    std::optional<ship::ShipState> last_ship;
    bool last_recorded = false;
  };
  Snapshot snapshot() const { return {monitor_.state(), last_, last_ship_, last_recorded_}; }
  void restore(const Snapshot& s) { monitor_.restore(s.monitor), last_ = s.last, last_ship_ = s.last_ship, last_recorded_ = s.last_recorded; }

 private:
  void record(const Sample& sample);
  Sample landing(const Sample& sample) const;
  const Scenario& s_;
  const Vehicle& v_;
  SampleSink sink_;
  ApproachMonitor monitor_;
  std::optional<Sample> last_;
  std::optional<ship::ShipState> last_ship_;
  bool last_recorded_ = false;
  VehicleResult result_;
};

}  // namespace landsim::sim
