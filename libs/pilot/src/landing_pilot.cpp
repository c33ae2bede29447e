#include "landsim/pilot/landing_pilot.hpp"

#include <algorithm>
#include <cmath>

#include "landsim/control/turn_coordination.hpp"

namespace landsim::pilot {
namespace {

control::HoldTargets speed_and_yaw_damper(double airspeed) {
  control::HoldTargets t;
  t.airspeed = airspeed;
  t.lateral = true;  // the yaw damper (its bank hold is overridden by the lateral pilot below)
  return t;
}

}  // namespace

double trim_elevator_at(const GlideslopeTrim& trim, double height) {
  if (height <= trim.front().first) return trim.front().second;
  for (std::size_t i = 1; i < trim.size(); ++i)
    if (height < trim[i].first) {
      const auto [h0, d0] = trim[i - 1];
      const auto [h1, d1] = trim[i];
      return d0 + (d1 - d0) * (height - h0) / (h1 - h0);
    }
  return trim.back().second;
}

LandingPilot::LandingPilot(const PilotSettings& s, const Controls& trim, GlideslopeTrim elevator_trim, double frame)
    : s_(s),
      glideslope_(s.glideslope, frame, 0.0),
      flare_(s.flare, frame, s.flare_law.height, 0.0),
      lateral_(s.lateral, frame),
      holds_(speed_and_yaw_damper(s.approach_speed), {}, {}, trim, frame),
      elevator_trim_(std::move(elevator_trim)),
      trim_rudder_(trim[kRudder]),
      trim_aileron_(trim[kAileron]) {}

Controls LandingPilot::step(const control::AutolandMeasurement& m) {
  const State& x = m.x;
  Controls u = holds_.step({x, m.airspeed, m.alpha, m.ground_velocity.y()});
  gear_height_ = m.gear_height;
  climb_rate_ = m.ground_velocity.y();
  const double glideslope_height = nav::received_glideslope_height(x[kXg], s_.ils);  // the path his ILS shows
  // The compensatory models give the increments; the trim is the one at the current height ([A]: δB_trim(t)).
  const double trim_here = trim_elevator_at(elevator_trim_, x[kYg]);
  trim_here_ = trim_here;
  const double on_glideslope = trim_here + glideslope_.elevator(x[kYg], glideslope_height);  // the ILS sees the aircraft
  if (!flaring_ && m.gear_height < s_.flare_law.height) {
    flaring_ = true;
    flare_trim_ = trim_here;  // [A]: from the trim elevator at H_flare
  }
  if (flaring_) {
    u[kElevator] = flare_trim_ + flare_.elevator(m.gear_height);
    if (!flare_throttle_) flare_throttle_ = u[kThrottle];  // docs/specification.md §10: the law starts from the throttle at H_flare
    u[kThrottle] = control::flare_throttle(s_.flare_law, *flare_throttle_, m.gear_height, s_.flare_law.height,
                                           m.ground_velocity.y(), flare_idle_);
  } else {
    u[kElevator] = on_glideslope;
  }
  // Bank command → aileron by the holds' bank law δэ = δэ0 − k_bank (γ − γ_cmd) − k_roll_rate ωx (holds.hpp).
  const double bank_cmd = std::clamp(lateral_.bank_command(nav::received_z(x[kXg], x[kZg], s_.ils)), -control::bank_limit(m.gear_height),
                                     control::bank_limit(m.gear_height));
  const double authority = control::Authority{}.aileron;
  u[kAileron] = trim_aileron_ + std::clamp(-bank_law_.k_bank * (x[kGamma] - bank_cmd) - bank_law_.k_roll_rate * x[kWx], -authority,
                           authority);
  u[kRudder] = control::coordinated_rudder(u[kRudder], m.beta, trim_rudder_, s_.k_sideslip);
  u[kElevator] = std::clamp(u[kElevator], -control::Authority{}.elevator, control::Authority{}.elevator);
  u[kThrottle] = std::clamp(u[kThrottle], 0.0, 1.0);
  last_ = u;
  return u;
}

Controls LandingPilot::take_over(const Controls& flown) {
  const double lever = flown[kThrottle];
  if (!flaring_) {
    holds_.align_throttle(lever);  // his speed law, from the lever he took
  } else if (s_.flare_law.thrust == control::FlareThrust::kR1) {  // throttle ∝ height: the same law through the lever
    flare_throttle_ = lever * s_.flare_law.height / std::max(gear_height_, 0.1);
  } else if (s_.flare_law.thrust != control::FlareThrust::kR3) {  // R2, R4: held from the lever (R3 idles)
    flare_throttle_ = lever;
  }
  if (flaring_) {
    last_[kThrottle] = control::flare_throttle(s_.flare_law, *flare_throttle_, gear_height_, s_.flare_law.height,
                                               climb_rate_, flare_idle_);
  } else {
    last_[kThrottle] = lever;
  }
  last_[kThrottle] = std::clamp(last_[kThrottle], 0.0, 1.0);
  return last_;
}

Controls LandingPilot::resume_from(const Controls& flown) {
  Controls u = take_over(flown);
  if (!flaring_) {
    glideslope_.align(flown[kElevator] - trim_here_);
    u[kElevator] = last_[kElevator] = flown[kElevator];
  }
  return u;
}

}  // namespace landsim::pilot
