#pragma once
// docs/specification.md §9, §10, §13: the modelled pilot flying the whole landing, as the pilot service and the
// in-process runner run him — always computing what he would do, flying when he has taken over:
//   elevator: the glideslope pilot on Δh1 = h − h_glideslope; below H_flare the flare pilot on Δh2 = h − H_flare,
//             from the trim elevator (the seed's δB = δB_trim + Δδ_упр);
//   throttle: the approach speed held as the autothrottle holds it (the seed models only the elevator) until
//             H_flare, then the flare thrust law R1…R4 (docs/specification.md §10);
//   aileron:  the lateral pilot's bank command on Z, flown by the holds' bank law; rudder: the yaw damper and turn
//             coordination (the airframe's own systems stay on when the pilot flies).
// The glideslope deviation is the aircraft's (its Yg against the ILS path at its Xg); the flare height is the
// main-gear height (the radio height the pilot flares by).
#include <utility>
#include <vector>

#include "landsim/control/autoland.hpp"
#include "landsim/pilot/flare_pilot.hpp"
#include "landsim/pilot/glideslope_pilot.hpp"
#include "landsim/pilot/lateral_pilot.hpp"

namespace landsim::pilot {

struct PilotSettings {
  CompensatoryParameters glideslope{2.0, 0.2, 0.3, 0.0015};  // T_D, T1, τ, K_stab (rad/m)
  CompensatoryParameters flare{2.0, 0.2, 0.3, 0.075 * units::kDeg};  // K_y (rad/m: the seed's 0.075 in deg/m)
  CompensatoryParameters lateral{1.0, 6.0, 0.3, 0.0005};   // K (rad of bank per m of Z)
  control::FlareLaw flare_law{19.3, 0.6, control::FlareThrust::kR2};  // H_flare (gear height, m), thrust law
  double approach_speed = 72;  // m/s
  double k_sideslip = 2.0;     // turn coordination (his feet: gentler than the autoland's kTurnCoordination)
  nav::IlsGeometry ils;
  // Issue 17: taking over above regulator_floor (m, centre of mass above the runway) he flies the §11 optimal
  // capture re-solved from that moment (sim::pilot_regulator_plan) for its tf, then these models.
  bool capture_regulator = false;
  double regulator_floor = 300.0;
};

// The trim elevator along the glideslope, δB_trim(θ = −3°)(h) of [A] §3 (it changes with the density): pairs
// (height of the centre of mass, m; elevator, rad), heights increasing; linear in between, held beyond.
using GlideslopeTrim = std::vector<std::pair<double, double>>;
double trim_elevator_at(const GlideslopeTrim& trim, double height);

class LandingPilot {
 public:
  // trim: the controls trimmed on the glideslope at the approach speed (the rudder, aileron and throttle trim; the
  // elevator's from `elevator_trim` at each height).
  LandingPilot(const PilotSettings& s, const Controls& trim, GlideslopeTrim elevator_trim, double frame);

  // Frame k: what the pilot does (his controls u_k).
  Controls step(const control::AutolandMeasurement& m);
  // He takes over at this frame: the throttle lever is where the automatics left it (`flown`), and his throttle goes
  // on from there (his speed law's integral aligned to the lever, or his flare law through the lever); the elevator
  // and aileron are his models' (no bumpless transfer: the difference is the takeover transient of
  // docs/specification.md §13). The throttle is continuous except where his law idles (R3, R4 once latched).
  Controls take_over(const Controls& flown);
  // Issue 17: he goes back to these models after flying a plan of his own (the §11 regulator) whose last controls were
  // `flown`: as take_over for the throttle, and the glideslope model aligned to the plan's elevator (his delay line
  // kept, docs/specification.md §9), so that the elevator goes on from where the plan left it. Returns this frame's
  // controls.
  Controls resume_from(const Controls& flown);
  bool flaring() const { return flaring_; }
  const PilotSettings& settings() const { return s_; }

 private:
  PilotSettings s_;
  GlideslopePilot glideslope_;
  FlarePilot flare_;
  LateralPilot lateral_;
  control::Holds holds_;  // the autothrottle and the yaw damper
  control::HoldGains bank_law_;
  GlideslopeTrim elevator_trim_;
  double trim_rudder_, trim_aileron_;
  bool flaring_ = false;
  Controls last_ = Controls::Zero();
  double gear_height_ = 0, climb_rate_ = 0;  // of the last step
  double flare_trim_ = 0;
  double trim_here_ = 0;  // the trim elevator at the last step's height
  std::optional<double> flare_throttle_;
  bool flare_idle_ = false;  // R4's latch
};

}  // namespace landsim::pilot
