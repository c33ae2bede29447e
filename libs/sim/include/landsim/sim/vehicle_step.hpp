#pragma once
// The per-frame step functions of one vehicle, shared by the in-process runner and the services
// (DESIGN "Time: lockstep"): the controls of step k from the state and air data of step k (autopilot holds
// and/or a scripted time history), and the derived outputs published with a state.
#include <optional>
#include <vector>

#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/control/bank_flight.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/control/ship_line_guidance.hpp"
#include "landsim/sim/scenario.hpp"

namespace landsim::sim {

// Controls(i, k) = f(VehicleState(i, k), AirData(i, k), own state): what the autopilot and the pilot services
// compute. Both run this same object, so both know at which step the pilot takes over (SPEC §13): the autopilot
// publishes its controls engaged until then, the pilot his from then on — and always what he would do.
class ControlSource {
 public:
  ControlSource(const Scenario& s, const Vehicle& v);
  // The engaged controls of step k: the automatic ones (holds, autoland, script), or the pilot's once he flies.
  Controls step(double t, const State& x, const atmosphere::AirData& air);
  // The autoland's mode transitions since the last call (empty without an autoland).
  std::vector<control::ModeChange> take_mode_changes();

  const Controls& automatic_controls() const { return automatic_; }        // of the last step
  const std::optional<Controls>& pilot_controls() const { return pilot_u_; }  // what the pilot would do
  bool pilot_engaged() const { return pilot_engaged_; }
  std::optional<double> takeover_time() const { return takeover_time_; }

 private:
  const Scenario& scenario_;
  const Vehicle& vehicle_;
  std::optional<control::Holds> holds_;
  std::optional<control::Autoland> autoland_;
  std::optional<pilot::LandingPilot> pilot_;
  std::optional<control::BankFlight> bank_flight_;      // the ship approach: level flight on a bank command …
  std::optional<control::ShipLineGuidance> ship_line_;  // … from the minimum-time program onto the moving line
  struct AutolandPlan {  // the autoland's design and settings (a deck landing builds it when the line is reached)
    control::AutopilotDesign design;
    control::AutolandSettings settings;
    double ny_trim;
  };
  std::optional<AutolandPlan> autoland_plan_;
  Controls last_ = Controls::Zero();  // u_{k−1}, as flown: the measured ny is the previous frame's
  Controls automatic_ = Controls::Zero();
  std::optional<Controls> pilot_u_;
  bool pilot_engaged_ = false;
  std::optional<double> takeover_time_;
};

// The controls trimmed on the 3° glideslope at the pilot's approach speed and a height (δB_trim(θ = −3°) of SPEC §9).
airframe::TrimResult glideslope_trim(const Scenario& s, const Vehicle& v, double airspeed, double height);

// The derived quantities published with a state (DESIGN data flow step 1) and recorded.
struct Derived {
  double alpha = 0, beta = 0, airspeed = 0, normal_load_factor = 0, gear_height = 0, climb_rate = 0;
};
Derived derive(const Scenario& s, const Vehicle& v, const State& x, const Controls& u, const atmosphere::AirData& air);

// Whether the state may go on (validity range, finite): the message names vehicle, time and what is wrong.
std::optional<std::string> divergence(const Scenario& s, const Vehicle& v, double t, long step, const State& x,
                                      const Controls& u, const atmosphere::AirData& air);

}  // namespace landsim::sim
