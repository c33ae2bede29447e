#pragma once
// The sum of a Dryden field's Fourier modes (dryden.cpp, docs/specification.md §3), built once for the baseline x86-64
// instruction set and once for AVX2 (dryden_modes_avx2.cpp), the one the machine has chosen at run time. The two give
// the same bits (issue 14; docs/atmosphere.md "Cost"): the same operations lane by lane, no fused multiply-add in
// either, and the lanes summed in one fixed order, so a run on a host with AVX2 and one without fly the same
// turbulence.
#include <Eigen/Core>

namespace landsim::atmosphere::modes {

constexpr int kBlock = 16;  // modes summed at a time; the table's rows are padded to whole blocks

// One row per mode, each column contiguous (DrydenField's storage).
struct Table {
  const double *kx, *ky, *kz;  // wavevector, units of 1/L
  const double *ax, *ay, *az;  // amplitude ⟂ k
  const double* phase;
  int rows;
};

// Σ a_n·cos(k_n·p + φ_n) in all components, in the horizontal ones (x, z) or in the vertical one (y), the others 0.
using Sum = Eigen::Vector3d (*)(const Table&, const Eigen::Vector3d&);
struct Sums {
  Sum all, horizontal, vertical;
};
Sums baseline_sums();
Sums avx2_sums();     // the baseline's on a machine or build without AVX2
bool avx2_runs();     // the AVX2 build of the sums exists and this CPU has AVX2

}  // namespace landsim::atmosphere::modes
