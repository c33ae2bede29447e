#pragma once
// Parameters shared by the docs/specification.md §11 and §12 requests: the criterion's weights k1…k7 ([A] (1)).
#include "landsim/optim/criterion.hpp"
#include "named_parameters.hpp"

namespace landsim::trajopt {

// k1…k7 from the request, each defaulting to `fallback`'s (the seed's with k3 → |k3|, docs/optimization.md).
inline optim::CriterionWeights criterion_weights(NamedParameters& p, const optim::CriterionWeights& fallback) {
  Eigen::Matrix<double, 7, 1> k = fallback.vector();
  for (int i = 0; i < 7; ++i) k[i] = p.optional("k" + std::to_string(i + 1), k[i], "");
  return optim::CriterionWeights::from_vector(k);
}

}  // namespace landsim::trajopt
