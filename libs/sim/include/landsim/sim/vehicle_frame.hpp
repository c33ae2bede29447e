#pragma once
// The plant's part of frame k (docs/architecture.md "Processes and data flow" steps 1 and 4), in the one order the
// in-process runner and landsim-plant share: the state checked (validity, the end time), integrated over the frame with
// the engaged controls and the air data of step k, the touchdown found inside the frame (docs/specification.md §1).
#include <optional>
#include <string>

#include "landsim/airframe/plant.hpp"
#include "landsim/ship/ship.hpp"
#include "landsim/sim/vehicle_result.hpp"

namespace landsim::sim {

struct FrameOutcome {
  std::optional<EndReason> end;  // the vehicle's run ends in this frame
  std::string message;           // kDiverged: what, when
  double t = 0;                  // of the state after the frame (the touchdown time inside it)
};

// Frame k of vehicle v from state x (replaced by the state at its end): ends with kDiverged or kEndTime before the
// integration, with kTouchdown after it when the main gear touched inside the frame.
// A vehicle landing on a deck that moves in a seaway (moving_deck) touches down on the deck's surface at the ship's
// state of step k carried over the frame (ship_at_k: the ship's topic; required then, else unused).
FrameOutcome fly_frame(const Scenario& s, const Vehicle& v, airframe::Plant& plant, long k, State& x, const Controls& u,
                       const atmosphere::AirData& air, const std::optional<ship::ShipState>& ship_at_k = std::nullopt);
// The same with the airframe's evaluation at state k in air k already made (sim::evaluation): the in-process runner
// records its derived outputs from the one it checks (issue 14: an evaluation is a sixth of a frame's airframe).
FrameOutcome fly_frame(const Scenario& s, const Vehicle& v, airframe::Plant& plant, long k, State& x, const Controls& u,
                       const atmosphere::AirData& air, const airframe::Evaluation<double>& at_k,
                       const std::optional<ship::ShipState>& ship_at_k = std::nullopt);
// The vehicle lands on the deck of a ship in a seaway: its touchdown needs the ship's state (issue 17).
bool moving_deck(const Scenario& s, const Vehicle& v);

// The state and controls at step 0: the trim of the scenario's request in the air the atmosphere gives at the trim
// point at t = 0 (AirData(i, −1) in a distributed run), or the scenario's given state.
struct InitialCondition {
  State x;
  Controls u;
};
InitialCondition initial_condition(const Scenario& s, const Vehicle& v, const atmosphere::AirData& air_at_trim_point);
// Where the trim of a vehicle is made (its Xg, Yg, Zg at t = 0); none for a given state.
std::optional<Eigen::Vector3d> trim_point(const Vehicle& v);

}  // namespace landsim::sim
