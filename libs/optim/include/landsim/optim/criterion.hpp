#pragma once
// docs/specification.md §11, [A] (1): the pilot's criterion of the glideslope capture and its terminal constraints.
//   J = Φ(x(tf)) + ∫ L(x, u) dt,
//   Φ = k1·εr²(tf) + k2·εk²(tf),
//   L = k3·(ωz1·Vx1)² + k4·(δT − δT0)² + k5·(δB − δB0)² + k6·(δH − δH0)² + k7·(δэ − δэ0)²
// (the printed ωz1·Vz1 in (1) is a misprint for ωz1·Vx1, docs/specification.md §11, cf. J3), and
//   Ψ = (Vz1, ωx1, ωy1, ωz1, γ)(tf) = 0.
// εr, εk are the angular deviations of [A] (docs/specification.md §3, libs/nav): εr = atan(Yg/(xgs − Xg)) − θгл,
// εk = atan(Zg/(xloc − Xg)), with the antennas at the aim point by default (the seed's form).
#include <Eigen/Core>
#include <array>

#include "landsim/core/state.hpp"
#include "landsim/nav/ils.hpp"

namespace landsim::optim {

inline constexpr int kConstraintSize = 5;
// The states Ψ fixes at tf, in the order of [A] §2 (docs/specification.md §11).
inline constexpr std::array<int, kConstraintSize> kConstrainedStates{kVz, kWx, kWy, kWz, kGamma};
using ConstraintVector = Eigen::Matrix<double, kConstraintSize, 1>;

struct CriterionWeights {
  // The seed's identified pilot ([A] §2, docs/specification.md §11). k3 < 0 rewards normal acceleration: see
  // docs/optimization.md.
  double k1 = 50, k2 = 50, k3 = -5.72e-2, k4 = 1.0, k5 = 1.85e-1, k6 = 1.85e-1, k7 = 4.77e-3;

  // The seed's weights with k3 → |k3|: J3 then penalises the normal acceleration, as [A]'s text says ("the pilot
  // tries to minimise the load factors acting on him"). With the printed k3 < 0, J is unbounded below on our
  // airframe (docs/optimization.md, tested): this is the criterion the capture from H1 is solved with.
  static CriterionWeights seed_with_load_penalty();

  Eigen::Matrix<double, 7, 1> vector() const;
  static CriterionWeights from_vector(const Eigen::Matrix<double, 7, 1>& k);
};

// The seed's terminal multipliers ν1…ν5 ([A] §2), for reference (the direct problem computes its own).
ConstraintVector seed_multipliers();

struct Criterion {
  CriterionWeights k;
  Controls trim = Controls::Zero();  // δT0, δB0, δH0, δэ0: the balance values of the flight regime
  nav::IlsGeometry ils = seed_ils();

  static nav::IlsGeometry seed_ils();  // glideslope and localizer antennas at the aim point, θгл = 3°

  double terminal(const State& xf) const;             // Φ
  State terminal_gradient(const State& xf) const;     // (∂Φ/∂x)ᵀ
  double running(const State& x, const Controls& u) const;           // L
  State running_state_gradient(const State& x) const;                // (∂L/∂x)ᵀ (only Vx1, ωz1 enter)
  Controls running_control_gradient(const Controls& u) const;        // (∂L/∂u)ᵀ
  static ConstraintVector constraints(const State& xf);              // Ψ
};

}  // namespace landsim::optim
