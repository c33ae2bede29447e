#pragma once
// A scenario file (deploy/scenarios/*.yaml, docs/scenario-file.md): the aircraft, the shared world (atmosphere,
// wind, ship), the frame, the end condition, and one or several vehicles, each with its initial state (trimmed,
// or explicit like the seed's point H1), its configuration and its guidance variant (open-loop controls or
// autopilot holds).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "landsim/airframe/aircraft.hpp"
#include "landsim/airframe/dynamics.hpp"
#include "landsim/airframe/trim.hpp"
#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/control/autoland.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/pilot/landing_pilot.hpp"
#include "landsim/ship/ship.hpp"
#include "landsim/sim/takeover.hpp"
#include "landsim/sim/touchdown_tolerances.hpp"

namespace landsim::sim {

// Control increments over the initial controls, piecewise linear in time (held after the last point).
struct ControlScript {
  std::vector<double> times;
  std::vector<Controls> increments;
  Controls at(double t) const;
};

// docs/specification.md §14: level flight onto the moving ship's final-approach line by the minimum-time bank program;
// with an `autoland` too, the landing on the deck from the line (docs/ship-landing.md).
struct ShipApproach {
  double altitude = 300;   // m
  double airspeed = 80;    // m/s
  double bank_limit = 0.5236;  // γ0, rad
  double along_limit = std::numeric_limits<double>::infinity();  // X_r of [S] (13), m from the touchdown point
};

struct Vehicle {
  int id = 1;                 // the DDS key; 1, 2, … in file order
  std::string name;           // "vehicle 1" unless named
  std::string configuration;
  std::optional<airframe::TrimRequest> trim;  // initial state by trim …
  State initial_state = State::Zero();        // … or given
  Controls initial_controls = Controls::Zero();
  ControlScript script;                       // open-loop increments (with or without holds)
  std::optional<control::HoldTargets> autopilot;  // the holds flown, if any
  std::optional<control::AutolandSettings> autoland;  // or the automatic landing (docs/specification.md §5–§7)
  std::optional<ShipApproach> ship_approach;           // or onto the moving ship's line (docs/specification.md §14)
  bool anthropocentric = false;  // the autoland flies the pilot's desired trajectory (docs/specification.md §13, desired_trajectory)
  bool pilot_flare_path = false;  // … its flare along his own flare's path, not [A]'s exponential (flare_shape)
  // The pilot's glideslope capture when solved before the run (anthropocentric_capture; the takeover study flies one
  // vehicle many times); none: the ControlSource solves it.
  std::optional<control::CapturePath> pilot_capture;
  std::optional<pilot::PilotSettings> pilot;           // the modelled pilot (docs/specification.md §9, §13): always computing …
  std::optional<Takeover> takeover;                    // … and flying from the takeover on

  // Onto the ship's line, then the autoland in the deck's axes (ship/deck_axes.hpp).
  bool lands_on_deck() const { return ship_approach && autoland; }
  // The pilot flies the landing (his flare, docs/specification.md §10): he takes over or there is no autoland.
  bool pilot_lands() const { return pilot && (takeover || !autoland); }
  // The approach speed of whoever flies the landing (m/s): the pilot's if he takes over or there is no autoland,
  // else the autoland's, else the trim's airspeed; NaN for a given initial state without either.
  double approach_speed() const {
    if (pilot_lands()) return pilot->approach_speed;
    if (autoland) return autoland->approach_speed;
    return trim ? trim->airspeed : std::numeric_limits<double>::quiet_NaN();
  }
  // The air of the nominal landing in the landing's axes (deck_landing.hpp's nominal_air), m/s: zero on a runway.
  Eigen::Vector3d nominal_wind = Eigen::Vector3d::Zero();
};

struct Scenario {
  std::string file;
  std::string aircraft_file;
  airframe::Aircraft aircraft;
  airframe::ModelOptions model;
  double frame = 0.01;          // s
  double runway_heading = 0;    // rad, true
  atmosphere::Atmosphere atmosphere;
  std::optional<ship::ShipParameters> ship;
  std::vector<Vehicle> vehicles;
  double end_time = 0;          // s
  bool stop_at_touchdown = true;
  int output_every = 1;         // frames per recorded row
  TouchdownTolerances tolerances;  // docs/specification.md §15
  // The landing's ILS (key `ils:`, docs/scenario-file.md "ILS"): every autoland's and pilot's, and the approach
  // monitor's (which measures from its true path). The aircraft above is the loaded one (key `loading:`).
  nav::IlsGeometry ils;

  const airframe::Configuration& config(const Vehicle& v) const { return aircraft.configuration(v.configuration); }
  const Vehicle& vehicle(int id) const;  // throws std::out_of_range
};

// Reads and validates the whole scenario, the aircraft file it names included, and solves every trim it asks
// for: everything that can be wrong is found here, before anything runs. Throws InputError.
Scenario load_scenario(const std::string& file);
// The same from a scenario's text, named `file` in messages and resolving a relative `aircraft:` path (the fuzz
// target's entry, tests/fuzz; load_scenario reads the file and comes here).
Scenario parse_scenario(const std::string& text, const std::string& file);

}  // namespace landsim::sim
