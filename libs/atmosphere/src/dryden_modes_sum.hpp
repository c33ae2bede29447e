#pragma once
// The body of the mode sum (dryden_modes.hpp), included by one source file per instruction set: internal linkage,
// so each file keeps its own build of it.
#include <cmath>

#include "dryden_modes.hpp"

namespace landsim::atmosphere::modes {
namespace {

using Doubles = Eigen::Array<double, kBlock, 1>;
using Floats = Eigen::Array<float, kBlock, 1>;
using Column = Eigen::Map<const Doubles, Eigen::Unaligned>;

// The lanes one after the other: Eigen's sum() adds them in an order of its packet size.
double lane_sum(const Doubles& lanes) {
  double total = 0.0;
  for (int i = 0; i < kBlock; ++i) total += lanes[i];
  return total;
}

// kBlock modes at a time in fixed-size arrays on the stack (no allocation a call), each component of the modes one
// vector operation. The phases are reduced to [−π, π] in double, then the cosines taken in single precision by
// Eigen's packet cosine (issue 14: libm's scalar cosf, and the allocations, were a quarter of a turbulent run):
// the turbulence is a random field, 1e-7 relative error in a mode is immaterial, and the same inputs give the same
// bits.
template <bool kX, bool kY, bool kZ>
Eigen::Vector3d sum(const Table& t, const Eigen::Vector3d& p) {
  // Round to nearest by adding and removing 1.5·2^52 (exact in IEEE double for |x| < 2^51): plain adds that
  // vectorize on any x86-64, unlike round() without SSE4.1.
  constexpr double kRound = 6755399441055744.0;
  Doubles sx = Doubles::Zero(), sy = Doubles::Zero(), sz = Doubles::Zero();
  for (int first = 0; first < t.rows; first += kBlock) {
    const Doubles phase = Column(t.kx + first) * p.x() + Column(t.ky + first) * p.y() +
                          Column(t.kz + first) * p.z() + Column(t.phase + first);
    const Doubles turns = ((phase * (0.5 / M_PI)) + kRound) - kRound;
    // Kept in double before the cast: Eigen casts an expression coefficient by coefficient, a stored array in
    // vector instructions.
    const Doubles reduced_double = phase - (2.0 * M_PI) * turns;
    const Floats reduced = reduced_double.cast<float>();
    const Floats cf = reduced.cos();
    const Doubles c = cf.cast<double>();
    if constexpr (kX) sx += Column(t.ax + first) * c;
    if constexpr (kY) sy += Column(t.ay + first) * c;
    if constexpr (kZ) sz += Column(t.az + first) * c;
  }
  return {lane_sum(sx), lane_sum(sy), lane_sum(sz)};
}

Sums sums() { return {&sum<true, true, true>, &sum<true, false, true>, &sum<false, true, false>}; }

}  // namespace
}  // namespace landsim::atmosphere::modes
