// docs/specification.md §9 ([A] §3): identification of (T_D, T1, τ, K) from synthetic glideslope records, clean and
// noisy (tolerances stated in docs/pilot.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "landsim/pilot/identification.hpp"
#include "pilot/synthetic_record.hpp"

namespace lp = landsim::pilot;
namespace pt = landsim::pilot::testing;

TEST(Identification, RecoversThePilotFromACleanRecord) {
  for (const auto& c : pt::identification_cases()) {
    const lp::IdentificationResult r = lp::identify(pt::synthetic_record(c.truth, pt::kFrameStep));
    const auto& p = r.parameters;
    // Within 1e-4 relative on T_D and K and 1e-4 s on T1 and τ (what it reaches: ≤ 2e-6, docs/pilot.md).
    EXPECT_NEAR(p.td, c.truth.td, 1e-4 * c.truth.td) << c.name;
    EXPECT_NEAR(p.gain, c.truth.gain, 1e-4 * c.truth.gain) << c.name;
    EXPECT_NEAR(p.t1, c.truth.t1, 1e-4) << c.name;
    EXPECT_NEAR(p.tau, c.truth.tau, 1e-4) << c.name;
    EXPECT_GT(r.variance_accounted_for, 1.0 - 1e-12) << c.name;
  }
}

TEST(Identification, RecoversThePilotFromANoisyRecord) {
  // 5 cm on Δh and 0.0005 rad on Δδ (white, σ). Stated tolerances (docs/pilot.md: the worst of 20 noise seeds, with a
  // margin): K within 0.5 %; T_D within 5 % or 0.04 s (a lag pole above the excitation's band is the hardest);
  // T1 and τ each within 0.08 s — they trade against each other along a shallow valley — while the low-frequency
  // effective lead T1 − τ is within 0.04 s.
  for (const auto& c : pt::identification_cases()) {
    const lp::IdentificationResult r = lp::identify(pt::synthetic_record(c.truth, pt::kFrameStep, {}, pt::kStatedNoise));
    const auto& p = r.parameters;
    EXPECT_NEAR(p.gain, c.truth.gain, 0.005 * c.truth.gain) << c.name;
    EXPECT_NEAR(p.td, c.truth.td, std::max(0.05 * c.truth.td, 0.04)) << c.name;
    EXPECT_NEAR(p.t1, c.truth.t1, 0.08) << c.name;
    EXPECT_NEAR(p.tau, c.truth.tau, 0.08) << c.name;
    EXPECT_NEAR(p.t1 - p.tau, c.truth.t1 - c.truth.tau, 0.04) << c.name;
    EXPECT_GT(r.variance_accounted_for, 0.99) << c.name;
  }
}

TEST(Identification, SaysWhetherTheEstimateIsAPlausibleGlideslopePilot) {
  EXPECT_TRUE(lp::identify(pt::synthetic_record({2.0, 0.2, 0.2, 0.01}, pt::kFrameStep)).within_glideslope_ranges);
  // A lead of 0.8 s is outside docs/specification.md §9's 0.01…0.5 s: identified, and flagged.
  const auto r = lp::identify(pt::synthetic_record({1.0, 0.8, 0.2, 0.01}, pt::kFrameStep));
  EXPECT_NEAR(r.parameters.t1, 0.8, 1e-4);
  EXPECT_FALSE(r.within_glideslope_ranges);
}

TEST(Identification, RejectsABadRecord) {
  lp::PilotRecord r{0.01, std::vector<double>(50, 0.0), std::vector<double>(50, 0.0)};
  EXPECT_THROW(lp::identify(r), std::invalid_argument);  // shorter than the burn-in
  r.deviation.resize(5000, 0.0);
  EXPECT_THROW(lp::identify(r), std::invalid_argument);  // unequal lengths
  r.output.resize(5000, 0.0);
  r.dt = 0.0;
  EXPECT_THROW(lp::identify(r), std::invalid_argument);
}
