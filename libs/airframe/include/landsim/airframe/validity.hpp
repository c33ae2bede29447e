#pragma once
// A state outside the model's validity range, or not finite, stops a run (docs/architecture.md "Behaviour under
// trouble").
#include <optional>
#include <string>

#include "landsim/airframe/dynamics.hpp"

namespace landsim::airframe {

// Returns what is wrong (naming the quantity, its value and the limit), or nothing.
std::optional<std::string> validity_violation(const State& x, const Evaluation<double>& e, const ValidityRange& v);

}  // namespace landsim::airframe
