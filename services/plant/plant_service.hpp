#pragma once
// landsim-plant's work (docs/specification.md §1, docs/architecture.md "Processes and data flow" steps 1 and 4): one
// or several vehicles. Trims each in the air the atmosphere gives at its trim point (VehicleState and AirData of step
// −1); publishes VehicleState(i, k) when step k is granted, with the controls flown over frame k − 1 and the source
// that flies frame k (the arbitration of docs/specification.md §13's takeover, sim::Arbiter); with AirData(i, k) and
// that source's Controls(i, k) flies frame k (sim::fly_frame, as the in-process runner does).
#include <map>
#include <optional>
#include <string>

#include "checkpoint.hpp"
#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/service.hpp"
#include "progress_report.hpp"
#include "ship.h"
#include "vehicle.h"
#include "vehicle_run.hpp"
#include "world.h"

namespace landsim::services {

class PlantService {
 public:
  // `vehicles`: the ids this plant flies (--vehicles; empty: every vehicle of the scenario).
  PlantService(landsim::dds::Service& service, const sim::Scenario& s, const std::string& vehicles);
  // Until the run stops; the process exit code.
  int run();

 private:
  void start();  // each vehicle's trim point out (its air comes as step −1), or its initial condition
  bool work();   // under the lock: the inputs taken; something to do (Participant::serve's ready)
  bool turn();   // every vehicle a step further where it can; false once every one has ended
  void turn(unsigned id, VehicleRun& r);
  void open_frame(unsigned id, VehicleRun& r);  // step k granted: who flies frame k, and state k out
  bool has_inputs(const VehicleRun& r) const;
  void publish(VehicleRun& r, long step, double t, bool touchdown);
  void end(VehicleRun& r, long step, double t, sim::EndReason reason, const std::string& message);

  landsim::dds::Service& service_;
  const sim::Scenario& s_;
  landsim::dds::BatchReader<landsim::msg::AirData> air_;
  landsim::dds::BatchReader<landsim::msg::Controls> controls_;
  landsim::dds::BatchWriter<landsim::msg::VehicleState> states_;
  landsim::dds::Writer<landsim::msg::VehicleEnd> ends_;
  // A deck landing in a seaway (issue 17): the ship's state of each step, for the deck's surface over the frame.
  std::optional<landsim::dds::BatchReader<landsim::msg::ShipState>> ship_;
  std::map<long, landsim::msg::ShipState> ships_;  // by step
  ProgressReport progress_;
  std::map<unsigned, VehicleRun> runs_;
  Checkpointing checkpoints_;
};

}  // namespace landsim::services
