// docs/specification.md §14: the analytic program against an independent brute-force search on 1000 random initial
// states.
//
// The search knows nothing of the maximum principle: it flies every three-segment program (s1, s2, s3) with
// s1 ≠ s2 ≠ s3, s ∈ {−1, 0, +1} (the two-segment ones are its rows with t1 = 0; (+1, −1, +1) is a three-turn
// program the seed excludes) — t1 on a grid over [0, τ_a], t2 scanned over [0, τ_a − t1], t3 from the heading
// condition ψ = ψ_П + 2πn for every n, the zero of the final z located by bisection along t2; the best row is then
// refined by golden section in t1. Its own closed-form legs integrate (6) exactly. Any program faster than the
// analytic τ_a has all its durations within [0, τ_a], so the window hides nothing.
// Asserted: the analytic is never slower than the search (tolerance 1e-9), and the search finds the analytic
// time within 1e-3 on at least 99% of the states (the misses are grids too coarse to catch a root pair).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>

#include "landsim/guidance/min_time_guidance.hpp"

using landsim::guidance::NormalisedProblem;

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kT1Points = 60, kT2Points = 120;

struct Flight {
  double z, psi;
};

// (6) integrated exactly over one leg.
Flight fly(Flight f, int sign, double t, double c, double k) {
  if (sign == 0) return {f.z + (std::sin(f.psi) + c) * t, f.psi};
  const double psi = f.psi + sign * k * t;
  return {f.z + c * t - (std::cos(psi) - std::cos(f.psi)) / (sign * k), psi};
}

class Search {
 public:
  Search(const NormalisedProblem& p, double window) : p_(p), window_(window) {}

  double best_time() {
    // The patterns: s1 ≠ s2 ≠ s3, s3 = ±1.
    const std::array<std::array<int, 3>, 8> patterns{{{0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {1, 0, 1},
                                                      {0, 1, -1}, {-1, 1, -1}, {1, 0, -1}, {-1, 0, -1}}};
    double best = kInf;
    std::array<int, 3> best_pattern{};
    double best_t1 = 0;
    for (const auto& s : patterns)
      for (int i = 0; i < kT1Points; ++i) {
        const double t1 = window_ * i / kT1Points;
        const double t = row(s, t1);
        if (t < best) best = t, best_pattern = s, best_t1 = t1;
      }
    if (!std::isfinite(best)) return best;
    // Golden section on t1 around the best grid point.
    const double h = window_ / kT1Points;
    double a = std::max(0.0, best_t1 - h), b = best_t1 + h;
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 40; ++it) {
      const double x1 = b - g * (b - a), x2 = a + g * (b - a);
      const double f1 = row(best_pattern, x1), f2 = row(best_pattern, x2);
      best = std::min({best, f1, f2});
      (f1 < f2 ? b : a) = (f1 < f2 ? x2 : x1);
    }
    return best;
  }

 private:
  // The fastest program of one pattern with this t1: the roots of z(τ_m) = 0 along t2, for every final n.
  double row(const std::array<int, 3>& s, double t1) const {
    const double c = p_.model.drift_across, k = p_.model.turn_rate;
    const Flight f1 = fly({p_.start.z, p_.start.psi}, s[0], t1, c, k);
    const double t2_max = window_ - t1;
    if (t2_max < 0) return kInf;
    // Final headings ψ_П + 2πn reachable with t3 ∈ [0, window] from any ψ2 of the row.
    const double psi2_lo = f1.psi - (s[1] < 0 ? k * t2_max : 0), psi2_hi = f1.psi + (s[1] > 0 ? k * t2_max : 0);
    const double reach = k * window_;
    const int n_lo = static_cast<int>(std::floor((std::min(psi2_lo, psi2_lo - s[2] * reach) - p_.line_heading) / kTwoPi));
    const int n_hi = static_cast<int>(std::ceil((std::max(psi2_hi, psi2_hi - s[2] * reach) - p_.line_heading) / kTwoPi));
    double best = kInf;
    for (int n = n_lo; n <= n_hi; ++n) {
      const double target = p_.line_heading + kTwoPi * n;
      // z at the end and the total time for this t2, or NaN if t3 is out of the window.
      const auto end = [&](double t2, double& total) {
        const Flight f2 = fly(f1, s[1], t2, c, k);
        const double t3 = s[2] * (target - f2.psi) / k;
        if (t3 < 0 || t3 > window_) return std::numeric_limits<double>::quiet_NaN();
        total = t1 + t2 + t3;
        return fly(f2, s[2], t3, c, k).z;
      };
      double prev_t2 = 0, total = 0;
      double prev_z = end(0, total);
      for (int j = 1; j <= kT2Points; ++j) {
        const double t2 = t2_max * j / kT2Points;
        const double z = end(t2, total);
        if (!std::isnan(z) && !std::isnan(prev_z) && (z <= 0) != (prev_z <= 0)) {
          double a = prev_t2, b = t2, za = prev_z;
          for (int it = 0; it < 60; ++it) {
            const double m = 0.5 * (a + b);
            const double zm = end(m, total);
            if ((zm <= 0) == (za <= 0)) a = m, za = zm; else b = m;
          }
          end(0.5 * (a + b), total);
          best = std::min(best, total);
        }
        prev_t2 = t2;
        prev_z = z;
      }
    }
    return best;
  }

  const NormalisedProblem& p_;
  double window_;
};

}  // namespace

TEST(BruteForce, AnalyticIsTheFastestOfAllThreeSegmentPrograms) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> z(-6, 6), psi(-std::numbers::pi, std::numbers::pi), drift(-0.5, 0.5),
      bank(20, 45);
  constexpr int kStates = 1000;
  int agree = 0, faster_found = 0;
  double worst_gap = 0, worst_excess = 0;
  for (int i = 0; i < kStates; ++i) {
    NormalisedProblem q;
    q.start = {z(rng), psi(rng), 0.0};
    q.model = {drift(rng), drift(rng), std::tan(bank(rng) * std::numbers::pi / 180)};
    q.line_heading = std::asin(-q.model.drift_across);
    const double analytic = landsim::guidance::min_time_program(q).total_time;
    const double brute = Search(q, analytic * (1 + 1e-9)).best_time();
    SCOPED_TRACE(testing::Message() << "case " << i << ": z0 = " << q.start.z << ", psi0 = " << q.start.psi
                                    << ", drift = " << q.model.drift_across << ", tg = " << q.model.turn_rate);
    EXPECT_GE(brute, analytic - 1e-9) << "the search found a faster program";
    if (brute < analytic - 1e-9) ++faster_found;
    worst_excess = std::max(worst_excess, analytic - brute);
    if (std::abs(brute - analytic) <= 1e-3) ++agree;
    else if (std::isfinite(brute)) worst_gap = std::max(worst_gap, brute - analytic);
  }
  std::cout << "brute force: " << agree << "/" << kStates << " within 1e-3 of the analytic time; "
            << faster_found << " faster (largest analytic − brute " << worst_excess << "); largest gap of a miss "
            << worst_gap << "\n";
  EXPECT_GE(agree, kStates * 99 / 100);
}
