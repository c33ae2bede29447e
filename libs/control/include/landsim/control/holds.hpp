#pragma once
// The basic autopilot holds (the runtime issue's autopilot; the journal's AFCS of docs/specification.md §5–§7 replaces
// them): pitch-attitude, altitude, airspeed (autothrottle), bank and heading holds, with a yaw damper. Classical
// discrete-time laws at the frame rate; gains in docs/autopilot-holds.md, chosen for the 747 data set and
// verified on the nonlinear aircraft (tests/unit/control).
#include <optional>
#include <string>

#include "landsim/core/state.hpp"

namespace landsim::control {

struct HoldGains {
  // Pitch (PI + rate): δB = δB0 + k_pitch·(ϑ − ϑ_cmd) + k_pitch_integral·∫(ϑ − ϑ_cmd) + k_pitch_rate·ωz
  // (+δB → nose down)
  double k_pitch = 2.0, k_pitch_integral = 0.2, k_pitch_rate = 2.0;
  // Altitude → climb-rate command → pitch command: Ḣ_cmd = clamp(k_height·(H_cmd − H), ±max_climb_rate);
  // ϑ_cmd = α_f + (Ḣ_cmd + k_climb·(Ḣ_cmd − Ḣ))/V, α_f the angle of attack through a first-order filter
  // (the path angle is what moves the height; α is what the pitch must add to it)
  double k_height = 0.15, max_climb_rate = 5.0, k_climb = 1.0, alpha_filter = 1.0;
  // Autothrottle: δT = δT0 + k_speed·(V_cmd − V) + k_speed_integral·∫(V_cmd − V)
  double k_speed = 0.05, k_speed_integral = 0.005;
  // Roll: δэ = −k_bank·(γ − γ_cmd) − k_roll_rate·ωx  (+δэ → right wing down)
  double k_bank = 2.0, k_roll_rate = 1.0;
  // Heading → bank command: γ_cmd = −k_heading·(ψ_cmd − ψ), limited (ψ positive nose left)
  double k_heading = 1.5, max_bank_command = 0.44;
  // Yaw damper on washed-out yaw rate: δH = −k_yaw_damper·washout(ωy)
  double k_yaw_damper = 1.0, yaw_washout = 3.0;
};

// Authority of the autopilot over the surfaces (not aircraft data).
struct Authority {
  double elevator = 0.35, aileron = 0.35, rudder = 0.44;  // rad, ±
};

// What a vehicle's autopilot holds (a guidance "variant" of the runtime issue). Unset = not held: the
// corresponding control stays at its initial value.
struct HoldTargets {
  std::optional<double> altitude;   // m
  std::optional<double> pitch;      // rad (used when altitude is not held)
  std::optional<double> airspeed;   // m/s
  std::optional<double> heading;    // rad
  std::optional<double> bank;       // rad (used when heading is not held; default wings level when lateral on)
  bool lateral = false;             // hold bank/heading and damp yaw
};

// The measured quantities the holds use, computed by the caller from the state and the air data.
struct Measurement {
  State x;
  double airspeed = 0;
  double alpha = 0;       // fuselage angle of attack, rad
  double climb_rate = 0;  // Ẏg
};

class Holds {
 public:
  // initial: the controls at the start (the trim), also the references δT0, δB0.
  Holds(HoldTargets targets, HoldGains gains, Authority authority, const Controls& initial, double frame);

  // u_k from the measurement at step k; advances the integrators to k+1.
  Controls step(const Measurement& m);

  // A takeover of the throttle lever (docs/specification.md §13): the speed integral shifted so that the last step's
  // throttle would have been `lever`; from there the autothrottle law goes on within its full range.
  void align_throttle(double lever);

  const HoldTargets& targets() const { return targets_; }

 private:
  HoldTargets targets_;
  HoldGains g_;
  Authority authority_;
  Controls u0_;
  double frame_;
  double speed_integral_ = 0, pitch_integral_ = 0;
  std::optional<double> alpha_filtered_;
  double yaw_rate_lowpass_ = 0;  // the washout's state
  double last_throttle_ = 0;     // the last step's throttle before the clamp
};

}  // namespace landsim::control
