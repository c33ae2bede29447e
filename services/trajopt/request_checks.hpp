#pragma once
// The checks of the request kinds (docs/trajopt.md "Request kinds and parameters"), pure — no DDS, no clock: from the
// named parameters (and the bulk data) to the libraries' problem. A bad request throws RequestError naming the
// parameter. The service's problems (problems.hpp) and the fuzz target (tests/fuzz) call these.
#include <array>
#include <vector>

#include "landsim/core/state.hpp"
#include "landsim/guidance/min_time_guidance.hpp"
#include "landsim/optim/criterion.hpp"
#include "landsim/optim/gradient_method.hpp"
#include "landsim/optim/inverse.hpp"
#include "landsim/optim/rosenbrock.hpp"
#include "named_parameters.hpp"

namespace landsim::trajopt {

// The units of the 12 states by kStateNames' order, as the requests give them.
inline constexpr std::array<const char*, kStateSize> kStateUnits{"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s",
                                                                 "rad", "rad", "rad", "m",     "m",     "m"};

// ship_guidance (docs/specification.md §14), answered on the receiving loop: its bounds keep the candidates' search
// short (the turns onto ψ_П + 2πn up to the best time: about tan γ0 · τ_best / 2π of them), so no request holds the
// loop.
struct ShipGuidanceRequest {
  guidance::GuidanceProblem problem;
  int samples = 50;
};
ShipGuidanceRequest check_ship_guidance(NamedParameters& p);

// glideslope_capture (docs/specification.md §11).
struct CaptureRequest {
  State x0;
  double tf = 30;
  int intervals = 10;
  optim::CriterionWeights k;
  optim::GradientOptions options;
  optim::DecisionBounds bounds;  // dT_min … dA_max, free_tf, tf_min, tf_max (issue 17)
  int samples = 100;
};
CaptureRequest check_glideslope_capture(NamedParameters& p);

// identify_criterion (docs/specification.md §12): its parameters and the record in `data` (17 numbers a sample).
struct IdentifyRequest {
  int intervals = 10;
  optim::CriterionWeights guess;
  int fixed = 4;
  optim::RosenbrockOptions options;
  optim::PilotRecord record;
};
IdentifyRequest check_identify_criterion(NamedParameters& p, const std::vector<double>& data);

}  // namespace landsim::trajopt
