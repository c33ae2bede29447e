#pragma once
// The discretised control of docs/specification.md §11: u(t) piecewise linear on a uniform grid of N intervals over [0,
// tf] (continuous, so the forward and adjoint integrations see no jumps). The parameters θ are the node values,
// node-major: θ[4·k + j] = u_j(t_k), t_k = k·tf/N. ∂u(t)/∂θ is the hat function φ_k(t).
#include <Eigen/Core>

#include "landsim/core/state.hpp"

namespace landsim::optim {

struct ControlGrid {
  double tf = 0;  // s
  int intervals = 0;

  int nodes() const { return intervals + 1; }
  int parameters() const { return kControlSize * nodes(); }
  double spacing() const { return tf / intervals; }

  // The interval holding t (clamped to [0, tf]) and the weight of its right node: u = (1−w)·θ_k + w·θ_{k+1}.
  struct Locus {
    int k;
    double w;
  };
  Locus locate(double t) const;
  Controls at(const Eigen::VectorXd& theta, double t) const;
  // θ holding u constant.
  Eigen::VectorXd constant(const Controls& u) const;
  // The lumped-mass quadrature weight ∫φ_k dt of node k (h, h/2 at the ends): the metric of [A]'s ∫…W⁻¹…dt.
  double node_weight(int k) const;
};

}  // namespace landsim::optim
