#pragma once
// docs/specification.md §8: the response of a proper W(p) to a unit step (or to initial conditions through a
// numerator), computed exactly on a time grid (controllable canonical form, the step held over each interval: matrix
// exponential, Eigen MatrixFunctions), and its metrics.
#include <vector>

#include "landsim/stability/transfer_function.hpp"

namespace landsim::stability {

struct Response {
  std::vector<double> t;
  std::vector<double> y;
};

// The unit-step response of w on [0, duration] at `points` equally spaced instants.
Response step_response(const TransferFunction& w, double duration, int points = 20001);
// The impulse response (the weighting function g(t) of [R] (30), (32)): the step response of p·W(p).
Response impulse_response(const TransferFunction& w, double duration, int points = 20001);

struct StepMetrics {
  double final_value;    // W(0)
  double overshoot;      // (max y − final) / final, ≥ 0 (a fraction: 0.047 is 4.7 %)
  double peak_time;      // s, the time of the maximum
  double rise_time;      // s, 10 % → 90 % of the final value
  double settling_time;  // s, the last time outside ±band × final
};
StepMetrics step_metrics(const Response& r, double final_value, double band = 0.02);
// Convenience: the metrics of w's step response over `duration`.
StepMetrics step_metrics(const TransferFunction& w, double duration, double band = 0.02);

}  // namespace landsim::stability
