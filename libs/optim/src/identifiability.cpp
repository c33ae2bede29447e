#include "landsim/optim/identifiability.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace landsim::optim {
namespace {

constexpr int kChannels = static_cast<int>(kStateSize) + static_cast<int>(kControlSize);

// The record's mean: every sample's state and controls, each divided by its channel's σ.
Eigen::VectorXd whitened_record(const CaptureProblem& p, const Eigen::VectorXd& theta, int samples,
                                const Eigen::Matrix<double, kChannels, 1>& sigma) {
  const std::vector<CaptureSample> s = simulate_capture(p, theta, samples);
  Eigen::VectorXd y(static_cast<Eigen::Index>(s.size()) * kChannels);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto at = static_cast<Eigen::Index>(i) * kChannels;
    y.segment<kStateSize>(at) = s[i].x.cwiseQuotient(sigma.head<kStateSize>());
    y.segment<kControlSize>(at + kStateSize) = s[i].u.cwiseQuotient(sigma.tail<kControlSize>());
  }
  return y;
}

// The bound on the weights (the first `weights` parameters of F) in the order k1…k7, the fixed one 0.
Eigen::Matrix<double, 7, 1> bound_of(const Eigen::MatrixXd& information, int fixed) {
  const Eigen::MatrixXd covariance =
      information.ldlt().solve(Eigen::MatrixXd::Identity(information.rows(), information.cols()));
  Eigen::Matrix<double, 7, 1> out = Eigen::Matrix<double, 7, 1>::Zero();
  Eigen::Index c = 0;
  for (int i = 0; i < 7; ++i) {
    if (i == fixed) continue;
    out[i] = std::sqrt(covariance(c, c));
    ++c;
  }
  return out;
}

}  // namespace

WeightBound cramer_rao_bound(const CaptureProblem& pilot, const Eigen::VectorXd& theta, const GradientOptions& options,
                             const SensorNoise& noise, int samples, int fixed, double step, double start_steps) {
  Eigen::Matrix<double, kChannels, 1> sigma;
  sigma << noise.state, noise.controls;
  if (!(sigma.array() > 0).all()) throw std::invalid_argument("cramer_rao_bound: every channel needs a positive σ");
  if (fixed < 0 || fixed > 6) throw std::invalid_argument("cramer_rao_bound: the fixed weight is k1…k7 (0…6)");
  WeightBound b;
  const auto record_of = [&](const CaptureProblem& p) {
    const GradientResult r = minimize_capture(p, theta, options);
    ++b.solves;
    if (r.status == GradientStatus::kMaxIterations)
      throw std::runtime_error("cramer_rao_bound: a re-solved capture did not converge");
    return whitened_record(p, r.theta, samples, sigma);
  };
  std::vector<Eigen::VectorXd> columns;
  for (int i = 0; i < 7; ++i) {  // ∂y/∂ln k_i
    if (i == fixed) continue;
    CaptureProblem up = pilot, down = pilot;
    Eigen::Matrix<double, 7, 1> ku = pilot.criterion.k.vector(), kd = ku;
    ku[i] *= 1 + step, kd[i] *= 1 - step;
    up.criterion.k = CriterionWeights::from_vector(ku);
    down.criterion.k = CriterionWeights::from_vector(kd);
    columns.push_back((record_of(up) - record_of(down)) / (2 * step));
  }
  const int weights = static_cast<int>(columns.size());
  for (int j = 0; j < kStateSize; ++j) {  // ∂y/∂x0_j per σ of x0_j
    CaptureProblem up = pilot, down = pilot;
    up.x0[j] += start_steps * noise.state[j], down.x0[j] -= start_steps * noise.state[j];
    columns.push_back((record_of(up) - record_of(down)) / (2 * start_steps));
  }
  Eigen::MatrixXd sensitivity(columns.front().size(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c) sensitivity.col(static_cast<Eigen::Index>(c)) = columns[c];
  const Eigen::MatrixXd information = sensitivity.transpose() * sensitivity;
  b.relative_std = bound_of(information, fixed);
  b.relative_std_start_known = bound_of(information.topLeftCorner(weights, weights), fixed);
  return b;
}

}  // namespace landsim::optim
