#pragma once
// docs/specification.md §7, [Z]: where the turn from the vectoring heading onto the localizer course starts — at |Z| <
// Zзад.
//
// Our reading of the printed formula (docs/autopilot-design.md, "Turn start from Z"):
//   Zзад = R (1 − cos(|Δφ| − φкорр)) + R' sin(|Δφ| − φкорр) + Zупр,
//   R = V² / (g tg 30°) (the printed 0.177 V², V ground speed in m/s), R' = 0.140 V²,
//   φкорр = 33.6° − 0.184 V (the printed 33.6 − 0.184 V/3.6 with V in km/h).
// The printed first term 0.177 V² (1 − Sкорр), Sкорр = sin(90° − Δφ + φкорр), is exactly the first term above;
// the printed second term sin(|Δφ| − Sкорр) subtracts a sine from an angle, which we read as sin(|Δφ| − φкорр).
namespace landsim::control {

struct TurnStartTerms {
  double turn;       // R (1 − cos(|Δφ| − φкорр)), m
  double lead;       // R' sin(|Δφ| − φкорр), m
  double wind_lead;  // Zупр, m
  double total() const { return turn + lead + wind_lead; }
};

// ground_speed m/s, intercept angle Δφвект rad (either sign), wind_lead Zупр m.
TurnStartTerms turn_start_offset(double ground_speed, double intercept_angle, double wind_lead = 0.0);
// [Z]: Zупр = (V_indicated − V_ground)·K_wind, K_wind depending on |Δφ| (its values are not printed). We take the
// speeds' difference as a pure crosswind gives it on the intercept heading, −w⊥ sin|Δφ| (w⊥ the wind across the course,
// positive drifting onto it, estimated from the ground and air velocities), so that a wind along the runway is not
// mistaken for one across it. wind_toward_course m/s, k_wind s; Zупр in m.
double crosswind_lead(double wind_toward_course, double intercept_angle, double k_wind);
// Our K_wind(|Δφ|), s, chosen with the crosswind capture tests (docs/autopilot-design.md, "Crosswind lead").
double crosswind_lead_gain(double intercept_angle);

// The geometry the formula is checked against: a coordinated turn (ψ̇ = g tg γ / V) from the intercept heading
// to the course, the bank rolled in and out at `roll_rate` to at most `bank`: the lateral distance covered, i.e. the
// offset at which such a turn must start to end on the course. roll_rate → ∞ gives R (1 − cos Δφ).
double kinematic_turn_offset(double ground_speed, double intercept_angle, double bank, double roll_rate);

}  // namespace landsim::control
