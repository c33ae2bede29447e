#pragma once
// A bad command line (exit 2): named before anything starts.
#include <stdexcept>

namespace landsim::orchestrator {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace landsim::orchestrator
