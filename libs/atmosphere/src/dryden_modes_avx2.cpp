// The mode sum built with -mavx2 on x86-64 (libs/atmosphere/CMakeLists.txt), without -mfma: twice the lanes of the
// baseline and the same bits (dryden_modes.hpp). Called only after avx2_runs() said the CPU has AVX2.
#include "dryden_modes_sum.hpp"

namespace landsim::atmosphere::modes {

#if defined(__AVX2__)
#if defined(__FMA__)
#error "the AVX2 mode sum must not fuse multiply-adds: the baseline does not"
#endif
Sums avx2_sums() { return sums(); }
bool avx2_runs() { return __builtin_cpu_supports("avx2"); }
#else
Sums avx2_sums() { return baseline_sums(); }
bool avx2_runs() { return false; }
#endif

}  // namespace landsim::atmosphere::modes
