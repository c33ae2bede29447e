#pragma once
// The B747-100 of deploy/aircraft and the seed's point H1 ([A] Table 1, docs/specification.md §11) for the optim tests.
#include <chrono>

#include "airframe/b747_fixture.hpp"
#include "landsim/optim/gradient_method.hpp"
#include "landsim/optim/identifiability.hpp"
#include "landsim/optim/inverse.hpp"

namespace optim_test {

// [A] Table 1, point H1.
inline landsim::State h1() {
  landsim::State x;
  x << 107.0, -12.38, -1.923, -1.342e-2, -1.992e-2, -1.812e-3, 4.847e-2, -5.855e-2, 2.035e-2, -1.208e4, 862.2, 551.8;
  return x;
}

// The capture from H1 in flaps 20 with the seed's weights verbatim (docs/optimization.md): the balance controls
// δT0, δB0 of the criterion are the trim of the B747 on a 3° glide path at H1's airspeed and height.
inline landsim::optim::CaptureProblem h1_problem(double tf, int intervals) {
  const auto& ac = ::b747();
  return landsim::optim::glideslope_capture(ac, ac.configuration("approach_flaps20"), h1(), tf, intervals);
}

// The capture from H1 with the seed's weights (k3 → |k3|), tf = 30 s, 10 intervals of 3 s, quasi-Newton metric.
struct SolvedCapture {
  landsim::optim::CaptureProblem problem;
  landsim::optim::GradientOptions options;
  landsim::optim::GradientResult result;
  double seconds;
};

// tight: the synthetic pilot of docs/specification.md §12. (8) measures the first-order residual itself, so it is
// solved to a tight one (1e-10 of its start), with rtol 1e-12: the integration noise (~rtol·J) sets the floor where the
// line search stops.
inline SolvedCapture solve_h1_capture(bool tight) {
  using namespace landsim::optim;
  SolvedCapture out{h1_problem(30.0, 10), {}, {}, 0};
  out.problem.criterion.k = CriterionWeights::seed_with_load_penalty();
  out.options.metric_update = Metric::kQuasiNewton;
  out.options.max_iterations = 300;
  if (tight) {
    out.problem.tolerances.relative = 1e-12;
    out.problem.tolerances.adjoint_relative = 1e-12;
    out.problem.tolerances.absolute *= 1e-2;
    out.problem.tolerances.cost_absolute *= 1e-2;
    out.problem.tolerances.adjoint_absolute = 1e-14;
    out.options.cost_tolerance = 1e-10;
    out.options.stationarity_tolerance = 1e-10;
  }
  const auto t0 = std::chrono::steady_clock::now();
  out.result = minimize_capture(out.problem, out.problem.grid.constant(out.problem.criterion.trim), out.options);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// The record of a capture for docs/specification.md §12: `samples` + 1 equally spaced samples of simulate_capture.
inline landsim::optim::InverseProblem record_of(const landsim::optim::CaptureProblem& p, const Eigen::VectorXd& theta, int samples) {
  landsim::optim::InverseProblem ip;
  ip.aircraft = p.aircraft;
  ip.configuration = p.configuration;
  ip.environment = p.environment;
  ip.model = p.model;
  ip.intervals = p.grid.intervals;
  ip.trim = p.criterion.trim;
  ip.ils = p.criterion.ils;
  for (const auto& s : landsim::optim::simulate_capture(p, theta, samples)) {
    ip.record.t.push_back(s.t);
    ip.record.x.push_back(s.x);
    ip.record.u.push_back(s.u);
  }
  return ip;
}

// The sensor grade of docs/optimization.md (§12's "full sensor-grade noise"): 0.05 m/s, 1e-4 rad/s, 1e-4 rad, 0.5 m;
// controls 1e-4.
inline landsim::optim::SensorNoise sensor_grade() {
  landsim::optim::SensorNoise n;
  n.state << 0.05, 0.05, 0.05, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 0.5, 0.5, 0.5;
  n.controls << 1e-4, 1e-4, 1e-4, 1e-4;
  return n;
}
inline landsim::optim::CriterionWeights wrong_guess(const landsim::optim::CriterionWeights& truth) {
  landsim::optim::CriterionWeights guess = truth;  // every free weight off by 30–50 %
  guess.k1 *= 1.5;
  guess.k2 *= 0.6;
  guess.k3 *= 1.4;
  guess.k5 *= 0.7;
  guess.k6 *= 1.3;
  guess.k7 *= 0.5;
  return guess;
}

}  // namespace optim_test
