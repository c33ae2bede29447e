#pragma once
// docs/specification.md §12: what one record can identify at all, whatever the method — the Cramér–Rao bound on the
// pilot's weights. The record is the pilot's optimal capture (§11) sampled with Gaussian sensor noise; its mean is y(k,
// x0), the direct problem's solution simulated at the samples, so the Fisher information of the weights is
// F = Σ_samples Σ_channels (∂y/∂ln k_i)(∂y/∂ln k_j) / σ², and any unbiased estimate of ln k_i has a variance of at
// least (F⁻¹)_ii. The start x0 is a nuisance parameter the record measures with the same noise (its 12 columns are
// in F as well); the bound with x0 known is given beside it. The criterion's scale is not identifiable (a multiple of
// J has the same optimum), so one weight is fixed — the normalisation of identify_pilot_criterion.
// ∂y/∂· by central differences of the re-solved direct problem, warm-started from the pilot's own solution.
#include <Eigen/Core>

#include "landsim/optim/gradient_method.hpp"

namespace landsim::optim {

struct SensorNoise {  // the standard deviation of each recorded channel
  State state = State::Zero();
  Controls controls = Controls::Zero();
};

struct WeightBound {
  Eigen::Matrix<double, 7, 1> relative_std;           // the bound on σ(ln k_i) ≈ σ(k_i)/k_i; 0 for the fixed weight
  Eigen::Matrix<double, 7, 1> relative_std_start_known;  // the same with x0 known exactly
  int solves = 0;                                      // direct problems solved
};

// pilot: the problem the record came from (its weights the truth), theta its solution; samples + 1 equally spaced
// samples of simulate_capture; fixed: 0-based index of the normalising weight (4: k5); step: the relative change of
// a weight in the central differences; the start's change is `start_steps` of its noise. Throws std::runtime_error
// when a re-solved problem does not converge or stall at the solution, std::invalid_argument for a zero σ.
WeightBound cramer_rao_bound(const CaptureProblem& pilot, const Eigen::VectorXd& theta, const GradientOptions& options,
                             const SensorNoise& noise, int samples, int fixed = 4, double step = 1e-2,
                             double start_steps = 10.0);

}  // namespace landsim::optim
