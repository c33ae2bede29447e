#include "landsim/sim/pilot_controls.hpp"

#include <stdexcept>
#include <utility>

#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

// A vehicle with nothing automatic is his from the start: nothing to take over from.
PilotControls::PilotControls(const Scenario& s, const Vehicle& v, RegulatorSolver regulator)
    : s_(s), v_(v), regulator_(std::move(regulator)), flying_(!v.autoland && !v.autopilot) {}

Controls PilotControls::step(const ControlInputs& in) {
  if (!pilot_) {  // his trims along the glideslope (docs/specification.md §9's δB_trim(θ = −3°)), in the nominal air of his landing
    const Vehicle flown = as_flown(v_, in);
    pilot::GlideslopeTrim elevator;
    for (double h : {0.0, 150.0, 300.0, 600.0, 1200.0})
      elevator.emplace_back(h, glideslope_trim(s_, flown, v_.pilot->approach_speed, h).u[kElevator]);
    pilot_.emplace(*v_.pilot, glideslope_trim(s_, flown, v_.pilot->approach_speed, 150.0).u, elevator, s_.frame);
  }
  control::AutolandMeasurement m = measure(s_, v_, in);  // in the landing's axes: the runway's or the deck's
  if (v_.lands_on_deck()) m = in_deck_axes(m, *in.ship);
  Controls u = pilot_->step(m);  // his models follow the approach all along
  if (in.engaged && !flying_) {
    u = pilot_->take_over(in.flown);  // the levers where the automatics left them
    flying_ = true;
    const pilot::PilotSettings& p = *v_.pilot;
    if (p.capture_regulator && in.x[kYg] > p.regulator_floor) {
      if (!regulator_) throw std::logic_error(v_.name + ": a takeover with capture: regulator, and no solver given");
      plan_ = regulator_(v_, in.x, in.t);
    }
  }
  if (plan_) {
    if (plan_->covers(in.t)) return plan_->at(in.t);
    u = pilot_->resume_from(plan_->at(in.t));  // the plan's end: his models from where it left the controls
    plan_.reset();
  }
  return u;
}

}  // namespace landsim::sim
