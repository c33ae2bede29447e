// docs/specification.md §8, [H]: the Hurwitz minors, the necessary conditions (4.4)/(4.5) and the sufficient condition
// (6.2), against roots computed independently (Eigen's companion-matrix eigenvalues).
#include <gtest/gtest.h>

#include <random>

#include "landsim/stability/hurwitz.hpp"

using landsim::stability::Polynomial;
namespace st = landsim::stability;

namespace {
bool stable_by_roots(const Polynomial& p) {
  for (const auto& r : p.roots())
    if (!(r.real() < 0.0)) return false;
  return true;
}
// A polynomial with the given roots: a real root and complex pairs (re, im), leading coefficient c.
Polynomial from_roots(const std::vector<double>& real, const std::vector<std::pair<double, double>>& pairs, double c) {
  Polynomial p{c};
  for (double r : real) p = p * Polynomial{-r, 1.0};
  for (auto [re, im] : pairs) p = p * Polynomial{re * re + im * im, -2.0 * re, 1.0};
  return p;
}
}  // namespace

TEST(Hurwitz, MatrixIsTheSeedsLayout) {
  // [H] (4.1) for n = 5: rows (a1 a3 a5 0 0), (a0 a2 a4 0 0), (0 a1 a3 a5 0), (0 a0 a2 a4 0), (0 0 a1 a3 a5).
  const Polynomial p{1, 2, 3, 4, 5, 6};
  Eigen::MatrixXd expected(5, 5);
  expected << 2, 4, 6, 0, 0, 1, 3, 5, 0, 0, 0, 2, 4, 6, 0, 0, 1, 3, 5, 0, 0, 0, 2, 4, 6;
  EXPECT_EQ(st::hurwitz_matrix(p), expected);
}

TEST(Hurwitz, KnownPolynomials) {
  EXPECT_TRUE(st::is_hurwitz(from_roots({-1, -2, -3}, {}, 1)));
  EXPECT_TRUE(st::is_hurwitz(from_roots({-0.5}, {{-0.1, 3.0}, {-2.0, 0.5}}, 2)));
  EXPECT_FALSE(st::is_hurwitz(from_roots({-1}, {{0.05, 1.0}}, 1)));   // a pair just right of the axis
  EXPECT_FALSE(st::is_hurwitz(from_roots({0.0, -1.0}, {}, 1)));       // a root at the origin
  EXPECT_FALSE(st::is_hurwitz(Polynomial{1, 1, 1, 1, 1, 1}));         // all positive, yet unstable
  // The third-order case: stable iff a1 a2 > a0 a3 (the second minor).
  EXPECT_TRUE(st::is_hurwitz(Polynomial{1, 2, 3, 5.9}));
  EXPECT_FALSE(st::is_hurwitz(Polynomial{1, 2, 3, 6.1}));
}

TEST(Hurwitz, MarginsAndConditions) {
  const Polynomial p{1, 2, 3, 4, 5};
  const auto mu = st::stability_margins(p);
  ASSERT_EQ(mu.size(), 2u);
  EXPECT_DOUBLE_EQ(mu[0], 1.0 * 4 / (2.0 * 3));  // (5.2) μ0 = a0 a3 / (a1 a2)
  EXPECT_DOUBLE_EQ(mu[1], 2.0 * 5 / (3.0 * 4));  // μ1 = a1 a4 / (a2 a3)
  const auto d = st::necessary_determinants(p);
  ASSERT_EQ(d.size(), 2u);  // k = 1 … n − 2
  EXPECT_DOUBLE_EQ(d[0], 2.0 * 3 - 1.0 * 4);  // (4.3) Δ1 = a1 a2 − a0 a3
  // (4.5) ⇔ every μk < 1; the sufficient condition is Σ μk < 1 (here 0.667 + 0.833 > 1).
  EXPECT_FALSE(st::sufficient_condition(p));
  // For n = 4 the sum condition is exactly Hurwitz (a1 a2 a3 > a0 a3² + a1² a4 ⇔ μ0 + μ1 < 1).
  EXPECT_EQ(st::sufficient_condition(p), st::is_hurwitz(p));
}

// Property tests of docs/specification.md §8: on random polynomials the necessary condition never rejects a stable one,
// and the sufficient one never accepts an unstable one; the Hurwitz verdict equals the roots' verdict.
TEST(Hurwitz, PropertiesOnRandomPolynomials) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> re(-3.0, 0.6), im(0.0, 3.0), lead(0.2, 5.0), coef(0.01, 10.0);
  std::uniform_int_distribution<int> degree(1, 8), coin(0, 1);
  int stable = 0, unstable = 0, sufficient = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Polynomial p;
    if (coin(rng)) {  // from roots, mostly near the stability boundary
      std::vector<double> real;
      std::vector<std::pair<double, double>> pairs;
      for (int n = degree(rng); n > 0;) {
        if (n >= 2 && coin(rng)) {
          pairs.emplace_back(re(rng), im(rng));
          n -= 2;
        } else {
          real.push_back(re(rng));
          n -= 1;
        }
      }
      p = from_roots(real, pairs, lead(rng));
    } else {  // positive coefficients, log-uniform
      std::vector<double> a(static_cast<std::size_t>(degree(rng) + 1));
      for (double& x : a) x = std::exp(std::log(coef(rng)));
      p = Polynomial(a);
    }
    const bool by_roots = stable_by_roots(p);
    // Skip the measure-zero boundary where rounding decides (a root within 1e-6 of the axis).
    bool near_axis = false;
    for (const auto& r : p.roots()) near_axis = near_axis || std::abs(r.real()) < 1e-6;
    if (near_axis) continue;
    ASSERT_EQ(st::is_hurwitz(p), by_roots) << "trial " << trial;
    if (by_roots) {
      ++stable;
      ASSERT_TRUE(st::necessary_condition(p)) << "the necessary condition rejected a stable polynomial, trial " << trial;
    } else {
      ++unstable;
      ASSERT_FALSE(st::sufficient_condition(p)) << "the sufficient condition accepted an unstable one, trial " << trial;
    }
    sufficient += st::sufficient_condition(p);
  }
  EXPECT_GT(stable, 3000);
  EXPECT_GT(unstable, 3000);
  EXPECT_GT(sufficient, 500);  // the sufficient condition does accept many
}
