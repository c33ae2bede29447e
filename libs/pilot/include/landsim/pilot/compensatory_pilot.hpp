#pragma once
// docs/specification.md §9 ([A] §3): the compensatory-tracking pilot,
//   T_D·dΔδ/dt + Δδ = K·[T1·dΔh(t − τ)/dt + Δh(t − τ)],
// i.e. Δδ = K·(T1·p + 1)/(T_D·p + 1)·e^(−τp)·Δh: a lead T1 (the pilot's adaptation to the task), a neuromuscular lag
// T_D, a reaction delay τ and a gain K (K_stab on the glideslope, K_y in the flare).
//
// Discretisation (docs/pilot.md): exact for an input held over each frame (zero-order hold). With
// (T1·p + 1)/(T_D·p + 1) = T1/T_D + (1 − T1/T_D)/(T_D·p + 1), frame k does, with u_k = Δh(t_k − τ) from the delay line,
//   Δδ_k = K·(T1/T_D)·u_k + w_k,   w_{k+1} = a·w_k + (1 − a)·K·(1 − T1/T_D)·u_k,   a = exp(−dt/T_D),
// so a step in Δh gives, at every frame, the continuous solution Δδ(t) = K·[1 − (1 − T1/T_D)·exp(−(t − τ)/T_D)].
#include "landsim/pilot/pure_delay.hpp"

namespace landsim::pilot {

struct CompensatoryParameters {
  double td;    // T_D, s: the neuromuscular lag (> 0)
  double t1;    // T1, s: the lead (≥ 0)
  double tau;   // τ, s: the reaction delay (≥ 0)
  double gain;  // K: output per metre of deviation (rad/m for the elevator and the bank)
};

class CompensatoryPilot {
 public:
  // Checks only that the model is well posed (T_D > 0, T1 ≥ 0, τ ≥ 0, all finite, dt > 0); the task ranges of
  // docs/specification.md §9 are checked by the task pilots (parameter_ranges.hpp). Starts at rest: zero history, zero
  // output.
  CompensatoryPilot(const CompensatoryParameters& p, double dt);

  // Frame k: the measured deviation Δh(t_k) (m) → the output Δδ(t_k), to be held over [t_k, t_k+1).
  double step(double deviation);

  // Bumpless start: the perceived history set to a steady `deviation` and the lag state chosen so that the next
  // step(deviation) returns `output` exactly (from there the output relaxes with T_D, without a jump).
  void reset(double output, double deviation);
  // Bumpless takeover keeping the delay line (the pilot has been watching): the lag state chosen so that the last
  // frame's delayed deviation would have given `output`; the next output differs from it only by the change of the
  // delayed deviation over one frame times K·T1/T_D.
  void align(double output);

  double output() const { return output_; }  // Δδ of the last step (or the reset value)
  const CompensatoryParameters& parameters() const { return p_; }
  double dt() const { return delay_.dt(); }

 private:
  CompensatoryParameters p_;
  PureDelay delay_;
  double decay_;        // a = exp(−dt/T_D)
  double feedthrough_;  // K·T1/T_D
  double lag_input_;    // (1 − a)·K·(1 − T1/T_D)
  double lag_ = 0.0;    // w_k
  double delayed_ = 0.0;  // u_{k−1}, the last delayed deviation
  double output_ = 0.0;
};

}  // namespace landsim::pilot
