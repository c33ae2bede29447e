#pragma once
// docs/specification.md §5, [L]: the analytic design of the trajectory autopilot's nested loops ny → Vy → H, from the
// free aircraft's normal-load-factor dynamics W(p) = k_ny / (T² p² + 2 ξ T p + 1) ([L] (1)). Every function returns
// the closed loop as a transfer function, so the stability toolkit (libs/stability) can judge it.
#include "landsim/core/constants.hpp"  // kGravity, [L]'s g
#include "landsim/stability/transfer_function.hpp"

namespace landsim::control {


// The PI regulator of the ny loop, normalised by k_ny: k̄Δny = k_ny kΔny, k̄и = k_ny kи ([L] (5)).
struct NyGains {
  double k_delta;
  double k_integral;
};

// [L] (52): the reduced astatic ny loop — real root equal to the oscillatory roots' real part (Vyshnegradsky):
// k̄Δny = 8/9 ξ², k̄и = 2ξ / (3T). Exists for every ξ > 0.
NyGains astatic_ny_gains(double xi, double t);
// [L] (13), (14): the exact reduction of (5) to a simple second-order loop of damping ξ̄; needs ξ ≥ 1 ((15)).
// Throws std::domain_error for ξ < 1.
NyGains reducible_ny_gains(double xi, double t, double xi_bar);
// [L] (9), (11): time constant and damping of the simple loop (8) that (13), (14) reduce (5) to.
double reduced_time_constant(double t, const NyGains& g);
double reduced_damping(double t, const NyGains& g);

// [L] (23): the pitch-damper gain μωz that raises the ny damping from ξ to ξd ≥ 1, for the aircraft's pitch-rate
// dynamics of gain k_ωz and lead time constant T_ωz ([L] (22)).
double pitch_damper_gain(double xi, double t, double k_wz, double t_wz, double xi_d);

// [L] (5): the closed astatic ny loop n_y / n_y^зад.
stability::TransferFunction ny_loop(double xi, double t, const NyGains& g);

// [L] (32) and (38): the gains of the flat-amplitude-response Vy and H loops around a simple ny loop (ξ̄, T̄):
// k_Vy = 1 / (4 g ξ̄ T̄) (1/(m/s) → ny), k_H = 1 / (8 ξ̄ T̄) (1/s: m → m/s).
double vy_gain(double xi_bar, double t_bar);
double height_gain(double xi_bar, double t_bar);
// [L] (30): Vy / Vy^зад around the simple ny loop; [L] (33) (with any k_Vy): H / H^зад around that.
stability::TransferFunction vy_loop_simple(double xi_bar, double t_bar, double k_vy);
stability::TransferFunction height_loop_simple(double xi_bar, double t_bar, double k_vy, double k_h);

// [L] (57)–(61): the damping ξopt of the second-order model (57) closest, in integral square error of the step
// responses' difference (58), to the astatic ny loop (5) with the gains (52). Independent of T.
double optimal_damping(double xi);
// The difference (58) itself, as W_Δ(p) (the p of the steps cancelled), for inspection against [L] (59).
stability::TransferFunction step_difference(double xi, double t, double xi_opt);

// [L] (63), (65): the Vy and H gains around the astatic ny loop, k_Vy = w / (4 g ξopt T), k̄_H = w / (8 ξopt T),
// with the weighting w (0.9 in [L]).
double astatic_vy_gain(double xi_opt, double t, double weight = 0.9);
double astatic_height_gain(double xi_opt, double t, double weight = 0.9);
// [L] (62), (64): the full Vy and H loops with the astatic ny loop inside.
stability::TransferFunction vy_loop_astatic(double xi, double t, const NyGains& g, double k_vy);
stability::TransferFunction height_loop_astatic(double xi, double t, const NyGains& g, double k_vy, double k_h);
// Issue 17: the H loop with an integral of the height error, Vy_cmd = (k_H + k_HI/p)(H_cmd − H): type 2 (no height
// offset for a constant reference error inside the Vy loop), judged by the stability toolkit like the others.
stability::TransferFunction height_loop_with_integral(double xi, double t, const NyGains& g, double k_vy, double k_h,
                                                      double k_hi);

}  // namespace landsim::control
