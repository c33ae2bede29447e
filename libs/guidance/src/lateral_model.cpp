// docs/specification.md §14, [S] (6), (12), (15)–(22).
#include "landsim/guidance/lateral_model.hpp"

#include <cmath>

namespace landsim::guidance {

LineState rate(const LineState& s, int bank_sign, const LateralModel& m) {
  return {std::sin(s.psi) + m.drift_across, bank_sign * m.turn_rate, std::cos(s.psi) + m.drift_along};
}

LineState turn(const LineState& s, int bank_sign, double dtau, const LateralModel& m) {
  // (15) ψ − ψ_H = ±tg γ0 τ; (16) z − z_H = (u_z − w_z)τ ∓ (cos ψ − cos ψ_H)/tg γ0; (17) likewise for x with sin.
  const double psi = s.psi + bank_sign * m.turn_rate * dtau;
  const double k = bank_sign * m.turn_rate;
  return {s.z + m.drift_across * dtau - (std::cos(psi) - std::cos(s.psi)) / k, psi,
          s.x + m.drift_along * dtau + (std::sin(psi) - std::sin(s.psi)) / k};
}

LineState straight(const LineState& s, double dtau, const LateralModel& m) {
  // (21), (22) at ψ = ±π/2; here at any ψ.
  return {s.z + (std::sin(s.psi) + m.drift_across) * dtau, s.psi, s.x + (std::cos(s.psi) + m.drift_along) * dtau};
}

LineState leg(const LineState& s, int bank_sign, double dtau, const LateralModel& m) {
  return bank_sign == 0 ? straight(s, dtau, m) : turn(s, bank_sign, dtau, m);
}

double turn_lateral_change(double psi_from, double psi_to, int bank_sign, const LateralModel& m) {
  // (18): z − z_H = ±(u_z − w_z)(ψ − ψ_H)/tg γ0 ∓ (cos ψ − cos ψ_H)/tg γ0.
  return bank_sign * (m.drift_across * (psi_to - psi_from) - (std::cos(psi_to) - std::cos(psi_from))) / m.turn_rate;
}

}  // namespace landsim::guidance
