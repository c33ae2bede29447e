#pragma once
// The landing on the moving deck (docs/ship-landing.md): a vehicle with `ship_approach` and `autoland` is flown onto
// the ship's line by the minimum-time program of docs/specification.md §14, then landed by the autoland of
// docs/specification.md §5–§7 in the deck's landing axes (ship/deck_axes.hpp). What the autoland and the pilot measure,
// and what the touchdown evaluation of docs/specification.md §15 reads, are taken in those axes.
#include "landsim/airframe/dynamics.hpp"
#include "landsim/control/autoland.hpp"
#include "landsim/ship/ship.hpp"
#include "landsim/sim/vehicle_result.hpp"

namespace landsim::sim {

// The air of the vehicle's nominal landing, in the axes of the landing (docs/specification.md §13's desired trajectory
// and the pilot's trims are made in it): still air for a runway; for the deck, the still air as it moves over the deck,
// −WK in the deck's axes (the ship's own headwind, and across the line what its drift and the angled line give): the
// vehicle's nominal_wind, set by the scenario.
airframe::Environment nominal_air(const Scenario& s, const Vehicle& v);

// The measurement with position, heading and ground velocity in the deck's axes (air data and attitudes unchanged).
control::AutolandMeasurement in_deck_axes(const control::AutolandMeasurement& world, const ship::ShipState& ship);

// The sample in the axes of the vehicle's landing: the deck's at the sample's time for a deck landing, else as it is.
// Position and heading change; the body velocities stay the earth-relative ones of the state.
// The ship's state at the sample's time is the one given (the ship's topic), or the scenario's ship's.
// Over the deck of a ship in a seaway (past the ramp, ramp_x: the scenario's tolerances.threshold_x), the height,
// the gear's height, the climb rate and the pitch are relative to the deck's surface under the aircraft (issue 17).
Sample in_landing_axes(const Vehicle& v, const Sample& world, const std::optional<ship::ShipState>& ship, double ramp_x);
Sample in_landing_axes(const Scenario& s, const Vehicle& v, const Sample& world);

}  // namespace landsim::sim
