#pragma once
// docs/specification.md §14, [S] (4)–(6), (11)–(12): lateral and along-line motion relative to the moving line,
// normalised by (5):
//   τ = t g/V,  z = Z g/V²,  x = X g/V²,  u = U/V,  w = W_K/V,
//   dz/dτ = sin ψ + u_z − w_z,  dψ/dτ = tg γ,  dx/dτ = cos ψ + u_x − w_x,  |γ| ≤ γ0.
// With a piecewise constant bank the motion is known in closed form: turns (15)–(20), straight legs (21)–(23).
namespace landsim::guidance {

// The normalised model's parameters.
struct LateralModel {
  double drift_across = 0.0;  // u_z − w_z
  double drift_along = 0.0;   // u_x − w_x
  double turn_rate = 0.0;     // tg γ0: |dψ/dτ| at the bank limit
};

// Normalised state relative to the line. ψ is unwrapped (it counts whole turns).
struct LineState {
  double z = 0.0;    // lateral offset, right of the line positive
  double psi = 0.0;  // heading relative to the line, right positive, rad
  double x = 0.0;    // along-line offset
};

// (5): the scales of one airspeed V.
struct Normalisation {
  double airspeed;  // V, m/s
  double gravity;   // g, m/s²
  double time_scale() const { return airspeed / gravity; }                 // s per unit τ
  double length_scale() const { return airspeed * airspeed / gravity; }    // m per unit z, x
};

// (6), (12) with the bank sign s ∈ {−1, 0, +1} (s·γ0): the state's rate.
LineState rate(const LineState& s, int bank_sign, const LateralModel& m);

// (15)–(17): a turn at the bank limit, sign ±1, for a time dτ ≥ 0.
LineState turn(const LineState& s, int bank_sign, double dtau, const LateralModel& m);
// (21), (22), generalised to any heading: wings level for dτ.
LineState straight(const LineState& s, double dtau, const LateralModel& m);
// Either of the two by the sign.
LineState leg(const LineState& s, int bank_sign, double dtau, const LateralModel& m);

// (18): the change in z of a turn of sign ±1 from ψ_H to ψ (±(ψ − ψ_H) ≥ 0).
double turn_lateral_change(double psi_from, double psi_to, int bank_sign, const LateralModel& m);

}  // namespace landsim::guidance
