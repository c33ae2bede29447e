#pragma once
// Dryden turbulence (MIL-F-8785C §3.7.2, low-altitude model; docs/specification.md §2) as a frozen random field shared
// by every vehicle of a world: the same seed, position and time give the same gust velocity to anyone who asks.
//
// Method: random Fourier modes of a homogeneous, isotropic, incompressible unit field whose 3-D energy spectrum is
// the Dryden one, E(k) = (8/π)·k⁴/(1 + k²)³ (unit σ, unit scale length). Along any straight line the field then has
// exactly the Dryden longitudinal spectrum for the component along the line and the transverse one across it.
// The low-altitude anisotropy is applied per component: the horizontal components use σ_u, L_u and the vertical
// one σ_w, L_w, each evaluated on the unit field at position / L. The field is carried by the mean wind (Taylor).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace landsim::atmosphere {
namespace modes {
struct Table;
struct Sums;
}  // namespace modes

// MIL-F-8785C low-altitude intensities by the wind speed at 20 ft: light 15 kt, moderate 30 kt, severe 45 kt.
struct DrydenScales {
  double sigma_u, sigma_w;  // m/s (σ_v = σ_u)
  double length_u, length_w;  // m (L_v = L_u)
};

// MIL-F-8785C (ft): L_w = h, L_u = h/(0.177 + 0.000823h)^1.2, σ_w = 0.1·W20, σ_u = σ_w/(0.177 + 0.000823h)^0.4
// for 10 ft ≤ h ≤ 1000 ft. Below 10 ft the 10 ft values hold; from 1000 to 2000 ft the scale lengths go linearly
// to the medium/high-altitude 1750 ft with σ kept at its 1000 ft value (docs/atmosphere.md).
DrydenScales dryden_scales(double height, double wind_at_20ft);

class DrydenField {
 public:
  DrydenField(std::uint64_t seed, double wind_at_20ft, int mode_count = 256);
  std::uint64_t seed() const { return seed_; }  // the field's: a run's manifest names it

  // Gust velocity (runway axes X, Y up, Z) at a position (runway axes, m) that the mean-wind advection has
  // already been taken out of (see WindField).
  Eigen::Vector3d at(const Eigen::Vector3d& position, double height) const;

  // The unit field (σ = 1, L = 1) at a normalized position: for tests of the spectrum.
  Eigen::Vector3d unit(const Eigen::Vector3d& p) const;

  // The mode sum is built for two instruction sets and the CPU's chosen once (src/dryden_modes.hpp); both give the
  // same bits. For the test that compares them: whether one runs here, and the unit field by one of them.
  enum class VectorIsa { kBaseline, kAvx2 };
  static bool runs_on(VectorIsa isa);
  Eigen::Vector3d unit_on(VectorIsa isa, const Eigen::Vector3d& p) const;

 private:
  // at() takes the horizontal components at p/L_u and the vertical one at p/L_w: each sum only those it needs.
  static const modes::Sums& sums();
  modes::Table table() const;
  std::uint64_t seed_;
  double wind_at_20ft_;
  // One row per Fourier mode: wavevector k (units of 1/L), amplitude ⟂ k, phase; each component's column
  // contiguous, so a component of every mode is one vector operation.
  Eigen::MatrixX3d wavevectors_, amplitudes_;
  Eigen::ArrayXd phases_;
};

}  // namespace landsim::atmosphere
