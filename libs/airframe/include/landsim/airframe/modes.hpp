#pragma once
// The classical modes of the linearized airframe (docs/specification.md §1): short period and phugoid from the
// longitudinal block (Vx1, Vy1, ωz1, ϑ), Dutch roll, roll subsidence and spiral from the lateral block (Vz1, ωx1, ωy1,
// γ). At a symmetric (wings-level, calm-air) trim the two blocks are decoupled exactly.
#include <complex>
#include <string>
#include <vector>

#include "landsim/airframe/jacobian.hpp"

namespace landsim::airframe {

struct Mode {
  std::string name;
  std::complex<double> eigenvalue;  // the one with Im ≥ 0 for a pair
  double natural_frequency() const { return std::abs(eigenvalue); }
  double damping_ratio() const { return -eigenvalue.real() / std::abs(eigenvalue); }
  double time_constant() const { return -1.0 / eigenvalue.real(); }  // aperiodic modes
};

struct ModalAnalysis {
  Mode short_period, phugoid, dutch_roll, roll, spiral;
  std::vector<std::complex<double>> longitudinal, lateral;  // all eigenvalues of each block
};

// Throws std::runtime_error when the blocks do not have the classical structure (two oscillatory longitudinal
// pairs; one lateral pair and two real roots), naming the eigenvalues found.
ModalAnalysis modes(const Linearization& lin);

}  // namespace landsim::airframe
