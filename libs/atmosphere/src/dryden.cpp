#include "landsim/atmosphere/dryden.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "landsim/core/units.hpp"
#include "dryden_modes.hpp"

namespace landsim::atmosphere {
namespace {

// A uniform double in [0, 1) from the 53 high bits: the same on every platform (std::uniform_real_distribution
// is implementation-defined, std::mt19937_64 is not).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// CDF of the wavenumber density p(k) = (16/(3π))·k⁴/(1 + k²)³ (the normalized Dryden energy spectrum).
double wavenumber_cdf(double k) {
  const double k2 = k * k;
  return 16.0 / (3.0 * M_PI) * (0.375 * std::atan(k) - k * (5.0 * k2 + 3.0) / (8.0 * (1.0 + k2) * (1.0 + k2)));
}

double sample_wavenumber(double u) {
  // Bisection on the monotone CDF, on a log scale; deterministic and accurate to 1e-12 relative.
  double lo = 1e-6, hi = 1e6;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    (wavenumber_cdf(mid) < u ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace

DrydenScales dryden_scales(double height, double wind_at_20ft) {
  const double ft = units::kFoot;
  const double h = std::clamp(height / ft, 10.0, 2000.0);
  const double hl = std::min(h, 1000.0);
  const double f = 0.177 + 0.000823 * hl;
  DrydenScales s;
  s.sigma_w = 0.1 * wind_at_20ft;
  s.sigma_u = s.sigma_w / std::pow(f, 0.4);
  double lu = hl / std::pow(f, 1.2), lw = hl;
  if (h > 1000.0) {
    const double t = (h - 1000.0) / 1000.0;
    lu += t * (1750.0 - lu);
    lw += t * (1750.0 - lw);
  }
  s.length_u = lu * ft;
  s.length_w = lw * ft;
  return s;
}

DrydenField::DrydenField(std::uint64_t seed, double wind_at_20ft, int mode_count)
    : seed_(seed), wind_at_20ft_(wind_at_20ft) {
  std::mt19937_64 rng(seed);
  // Padded to whole blocks of unit() with modes of no amplitude, which add exactly nothing.
  const int rows = (mode_count + modes::kBlock - 1) / modes::kBlock * modes::kBlock;
  wavevectors_ = Eigen::MatrixX3d::Zero(rows, 3);
  amplitudes_ = Eigen::MatrixX3d::Zero(rows, 3);
  phases_ = Eigen::ArrayXd::Zero(rows);
  // Each mode carries an equal share of the kinetic energy: ⟨|u|²⟩ = 3 for the unit field.
  const double amplitude = std::sqrt(6.0 / mode_count);
  for (int n = 0; n < mode_count; ++n) {
    const double k = sample_wavenumber(uniform(rng));
    const double cos_t = 2.0 * uniform(rng) - 1.0, phi = 2.0 * M_PI * uniform(rng);
    const double sin_t = std::sqrt(1.0 - cos_t * cos_t);
    const Eigen::Vector3d dir(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t);
    // A unit vector ⟂ dir at a uniform angle: incompressibility (k·u = 0).
    const Eigen::Vector3d e1 = dir.unitOrthogonal(), e2 = dir.cross(e1);
    const double chi = 2.0 * M_PI * uniform(rng);
    wavevectors_.row(n) = (k * dir).transpose();
    amplitudes_.row(n) = (amplitude * (std::cos(chi) * e1 + std::sin(chi) * e2)).transpose();
    phases_[n] = 2.0 * M_PI * uniform(rng);
  }
}

modes::Table DrydenField::table() const {
  return {wavevectors_.col(0).data(), wavevectors_.col(1).data(), wavevectors_.col(2).data(),
          amplitudes_.col(0).data(),  amplitudes_.col(1).data(),  amplitudes_.col(2).data(),
          phases_.data(),             static_cast<int>(phases_.size())};
}

const modes::Sums& DrydenField::sums() {
  static const modes::Sums chosen = modes::avx2_runs() ? modes::avx2_sums() : modes::baseline_sums();
  return chosen;
}

Eigen::Vector3d DrydenField::unit(const Eigen::Vector3d& p) const { return sums().all(table(), p); }

Eigen::Vector3d DrydenField::unit_on(VectorIsa isa, const Eigen::Vector3d& p) const {
  return (isa == VectorIsa::kAvx2 ? modes::avx2_sums() : modes::baseline_sums()).all(table(), p);
}

bool DrydenField::runs_on(VectorIsa isa) { return isa == VectorIsa::kBaseline || modes::avx2_runs(); }

Eigen::Vector3d DrydenField::at(const Eigen::Vector3d& position, double height) const {
  if (wind_at_20ft_ == 0.0) return Eigen::Vector3d::Zero();
  const DrydenScales s = dryden_scales(height, wind_at_20ft_);
  const modes::Table t = table();
  const Eigen::Vector3d horizontal = sums().horizontal(t, position / s.length_u);
  const double vertical = sums().vertical(t, position / s.length_w)[1];
  return {s.sigma_u * horizontal[0], s.sigma_w * vertical, s.sigma_u * horizontal[2]};
}

}  // namespace landsim::atmosphere
