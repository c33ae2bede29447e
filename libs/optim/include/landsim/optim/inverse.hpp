#pragma once
// docs/specification.md §12, [A] §2: identifying the pilot's criterion from a record x(t), u(t) of a glideslope
// capture. For trial weights k and multipliers ν, p(t) is integrated backwards along the record from (6), (7) and
//   I = ([−∂Φ/∂t + H]tf)² + ∫ Σ_i (∂H/∂u_i)² dt                                   (8)
// is minimised by Rosenbrock's method. As implemented:
// - tf is fixed in our direct problem (§11), so the transversality term [−∂Φ/∂t + H]tf is no condition of
//   optimality and is left out (docs/optimization.md);
// - ∫|H_u|² dt is taken on the control grid the pilot is modelled with: Σ_k |∫φ_k H_u dt|² / ∫φ_k dt (the
//   lumped-mass projection; for the grid's controls the stationarity condition is ∫φ_k H_u dt = 0, and the
//   identity ∫|H_u|²dt = Σ|∫φ_k H_u|²/∫φ_k holds for H_u in the grid's span);
// - (6), (7) are linear in (k1, k2, k3, ν) and ∂L/∂u in (k4…k7), so H_u = Σ_c a_c·h_c(t) over the 12
//   parameters a = (k1…k7, ν1…ν5): one backward CVODES integration of the 8 adjoint columns gives every h_c, and
//   I(a) = ‖M·a‖² exactly. Rosenbrock searches k (k4 = 1 fixes the scale); ν enters linearly and is the
//   least-squares solution for each trial k (eliminating it changes no minimum).
#include <Eigen/Core>
#include <vector>

#include "landsim/airframe/dynamics.hpp"
#include "landsim/optim/control_grid.hpp"
#include "landsim/optim/criterion.hpp"
#include "landsim/optim/rosenbrock.hpp"

namespace landsim::optim {

// A recorded capture: increasing times from 0 to tf, the state and controls at each.
struct PilotRecord {
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Controls> u;
};

struct InverseProblem {
  const airframe::Aircraft* aircraft = nullptr;
  const airframe::Configuration* configuration = nullptr;
  airframe::Environment environment;
  airframe::ModelOptions model;
  PilotRecord record;
  int intervals = 10;                 // the control grid of the pilot model over [0, tf]
  Controls trim = Controls::Zero();   // δT0 … δэ0
  nav::IlsGeometry ils = Criterion::seed_ils();
  double relative_tolerance = 1e-10, absolute_tolerance = 1e-12;
};

inline constexpr int kCriterionParameters = 7 + kConstraintSize;  // k1…k7, ν1…ν5
using CriterionParameters = Eigen::Matrix<double, kCriterionParameters, 1>;

// I(a) = ‖M·a‖² (without the tf term), a = (k1…k7, ν1…ν5).
struct PilotResiduals {
  Eigen::Matrix<double, Eigen::Dynamic, kCriterionParameters> m;

  double objective(const CriterionParameters& a) const { return (m * a).squaredNorm(); }
  // The ν minimising I for the weights k.
  ConstraintVector best_multipliers(const CriterionWeights& k) const;
};

// The backward pass along the record. Throws std::invalid_argument on a malformed record.
PilotResiduals pilot_residuals(const InverseProblem& problem);

struct Identification {
  CriterionWeights k;
  ConstraintVector nu = ConstraintVector::Zero();
  double objective = 0;    // I at (k, ν)
  double objective0 = 0;   // I at the initial guess (with its best ν)
  RosenbrockResult search;
};

// Rosenbrock over the six weights other than `fixed` (0-based: 3 is k4), each relative to the guess
// (k_i = guess_i·z_i, z0 = 1); the fixed one keeps its guess value, the normalisation (the seed's k4 = 1).
// A normalisation on a channel the record hardly excites leaves the scale to the noise (docs/optimization.md).
Identification identify_pilot_criterion(const InverseProblem& problem, const CriterionWeights& guess,
                                        const RosenbrockOptions& options = {}, int fixed = 3);

}  // namespace landsim::optim
