#pragma once
// Linearization of the airframe (docs/specification.md §1): exact ∂f/∂x, ∂f/∂u by forward-mode automatic
// differentiation (Eigen AutoDiff, needed later by the CVODES adjoints of docs/specification.md §11), and central
// finite differences to check them.
#include <Eigen/Core>

#include "landsim/airframe/dynamics.hpp"

namespace landsim::airframe {

struct Linearization {
  Eigen::Matrix<double, kStateSize, kStateSize> a;    // ∂f/∂x
  Eigen::Matrix<double, kStateSize, kControlSize> b;  // ∂f/∂u
};

Linearization jacobians(const State& x, const Controls& u, const Environment& env, const Aircraft& ac,
                        const Configuration& cfg, const ModelOptions& opt = {});

// Central differences with step h_i = relative_step·max(|z_i|, 1).
Linearization finite_difference_jacobians(const State& x, const Controls& u, const Environment& env,
                                          const Aircraft& ac, const Configuration& cfg, const ModelOptions& opt = {},
                                          double relative_step = 1e-6);

}  // namespace landsim::airframe
