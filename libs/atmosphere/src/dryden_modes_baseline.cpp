// The mode sum for the baseline x86-64 instruction set (SSE2), or the target's own elsewhere (dryden_modes.hpp).
#include "dryden_modes_sum.hpp"

namespace landsim::atmosphere::modes {

Sums baseline_sums() { return sums(); }

}  // namespace landsim::atmosphere::modes
