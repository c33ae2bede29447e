// docs/specification.md §8, [L] (60): the integral square error by the determinant formula, against numerical
// integration of the impulse response squared, against closed forms, and the printed 5×5 matrix of (60) with its
// misprint.
#include <gtest/gtest.h>

#include <random>

#include "landsim/stability/hurwitz.hpp"
#include "landsim/stability/integral_square_error.hpp"
#include "landsim/stability/step_response.hpp"

using landsim::stability::Polynomial;
using landsim::stability::TransferFunction;
namespace st = landsim::stability;

namespace {
double ise_by_integration(const TransferFunction& w, double duration) {
  const st::Response r = st::impulse_response(w, duration, 200001);
  double sum = 0.0;
  for (std::size_t k = 1; k < r.y.size(); ++k)
    sum += 0.5 * (r.y[k] * r.y[k] + r.y[k - 1] * r.y[k - 1]) * (r.t[k] - r.t[k - 1]);
  return sum;
}
}  // namespace

TEST(IntegralSquareError, ClosedForms) {
  // 1/(Tp + 1): h = e^{−t/T}/T, I = 1/(2T).
  EXPECT_NEAR(st::integral_square_error({Polynomial{1}, Polynomial{1, 2.0}}), 0.25, 1e-15);
  // ω²/(p² + 2ζωp + ω²): I = ω / (4ζ).
  const double w = 2.0, z = 0.3;
  EXPECT_NEAR(st::integral_square_error({Polynomial{w * w}, Polynomial{w * w, 2 * z * w, 1}}), w / (4 * z), 1e-12);
}

TEST(IntegralSquareError, EqualsNumericalIntegration) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> re(-2.0, -0.3), im(0.0, 2.0), b(-2.0, 2.0);
  for (int n = 1; n <= 7; ++n) {
    Polynomial den{1.0};
    int m = n;
    while (m > 0) {
      if (m >= 2) {
        const double a = re(rng), c = im(rng);
        den = den * Polynomial{a * a + c * c, -2 * a, 1};
        m -= 2;
      } else {
        den = den * Polynomial{-re(rng), 1};
        m -= 1;
      }
    }
    std::vector<double> num(static_cast<std::size_t>(n));
    for (double& x : num) x = b(rng);
    const TransferFunction tf{Polynomial(num), den};
    const double formula = st::integral_square_error(tf);
    EXPECT_NEAR(formula, ise_by_integration(tf, 60.0), 1e-6 * std::max(1.0, formula)) << "order " << n;
  }
}

TEST(IntegralSquareError, ThePrintedMatrixOf60HasAMisprintInItsLastElement) {
  const Polynomial a{6, 5, 4, 3, 2, 1};
  const Eigen::MatrixXd m = st::ise_matrix(a);
  // [L] (60) as printed, rows 1–4 and the last row (0, 0, a0, −a2, a1).
  Eigen::MatrixXd printed(5, 5);
  printed << a[0], -a[2], a[4], 0, 0, 0, a[1], -a[3], a[5], 0, 0, -a[0], a[2], -a[4], 0, 0, 0, -a[1], a[3], -a[5], 0,
      0, a[0], -a[2], a[1];
  EXPECT_EQ(m.topRows(4), printed.topRows(4));
  EXPECT_EQ(m.row(4).head(4), printed.row(4).head(4));
  EXPECT_EQ(m(4, 4), a[4]);  // the pattern (and the integration test above): a4, not a1
}

TEST(IntegralSquareError, RefusesWhatHasNoFiniteIntegral) {
  EXPECT_THROW(st::integral_square_error({Polynomial{1, 1}, Polynomial{1, 1}}), std::invalid_argument);
  EXPECT_THROW(st::integral_square_error({Polynomial{1}, Polynomial{-1, 1}}), std::invalid_argument);
}
