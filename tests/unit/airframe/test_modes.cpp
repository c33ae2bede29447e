// Modes of the numerical linearization against the modes of the published linear derivatives (docs/specification.md §1:
// 5 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "airframe/b747_fixture.hpp"
#include "airframe/published_b747.hpp"
#include "landsim/airframe/modes.hpp"
#include "landsim/airframe/trim.hpp"

using namespace landsim;
using namespace landsim::airframe;

namespace {

ModalAnalysis modes_at(const char* config, const published::Condition& c) {
  TrimRequest req;
  req.airspeed = c.mach_speed;
  const auto& ac = b747();
  const auto& cfg = ac.configuration(config);
  const TrimResult t = trim(ac, cfg, req);
  return modes(jacobians(t.x, t.u, req.environment, ac, cfg));
}

// Oscillatory: natural frequency and damping ratio each within the tolerance; aperiodic: the eigenvalue.
void expect_mode(const Mode& ours, std::complex<double> reference, double tolerance) {
  std::cout << "  " << ours.name << ": ours " << ours.eigenvalue << " (ωn " << ours.natural_frequency() << ", ζ "
            << ours.damping_ratio() << "), reference " << reference << " (ωn " << std::abs(reference) << ", ζ "
            << -reference.real() / std::abs(reference) << ")\n";
  if (reference.imag() != 0) {
    const double wn = std::abs(reference), zeta = -reference.real() / wn;
    EXPECT_NEAR(ours.natural_frequency() / wn, 1.0, tolerance) << ours.name << " ωn " << ours.natural_frequency();
    EXPECT_NEAR(ours.damping_ratio() / zeta, 1.0, tolerance) << ours.name << " ζ " << ours.damping_ratio();
  } else {
    EXPECT_NEAR(ours.eigenvalue.real() / reference.real(), 1.0, tolerance) << ours.name << " λ " << ours.eigenvalue;
  }
}

std::complex<double> pick(const std::vector<std::complex<double>>& roots, bool oscillatory, bool fastest) {
  std::vector<std::complex<double>> c;
  for (auto r : roots)
    if (oscillatory ? r.imag() > 1e-9 : std::abs(r.imag()) < 1e-12) c.push_back(r);
  std::sort(c.begin(), c.end(), [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  return fastest ? c.front() : c.back();
}

TEST(ReferenceModel, ReproducesCaugheysPublishedRoots) {
  // Guards the test's own textbook model before it judges ours.
  const auto r = published::textbook_roots(published::kCondition2);
  auto close = [](std::complex<double> a, std::complex<double> b) { return std::abs(a - b) / std::abs(b) < 0.01; };
  EXPECT_TRUE(close(pick(r.longitudinal, true, true), published::kShortPeriod2));
  EXPECT_TRUE(close(pick(r.longitudinal, true, false), published::kPhugoid2));
  EXPECT_TRUE(close(pick(r.lateral, true, true), published::kDutchRoll2));
  EXPECT_TRUE(close(pick(r.lateral, false, true), published::kRoll2));
  EXPECT_TRUE(close(pick(r.lateral, false, false), published::kSpiral2));
}

TEST(Modes, ApproachConfigurationMatchesCaugheysPublishedModes) {
  const ModalAnalysis m = modes_at("approach_flaps20", published::kCondition2);
  expect_mode(m.short_period, published::kShortPeriod2, 0.05);
  expect_mode(m.phugoid, published::kPhugoid2, 0.05);
  expect_mode(m.dutch_roll, published::kDutchRoll2, 0.05);
  expect_mode(m.roll, published::kRoll2, 0.05);
  expect_mode(m.spiral, published::kSpiral2, 0.05);
}

TEST(Modes, LandingConfigurationMatchesTheModesOfItsPublishedDerivatives) {
  const ModalAnalysis m = modes_at("landing_flaps30", published::kCondition1);
  const auto r = published::textbook_roots(published::kCondition1);
  expect_mode(m.short_period, pick(r.longitudinal, true, true), 0.05);
  expect_mode(m.phugoid, pick(r.longitudinal, true, false), 0.05);
  expect_mode(m.dutch_roll, pick(r.lateral, true, true), 0.05);
  expect_mode(m.roll, pick(r.lateral, false, true), 0.05);
  expect_mode(m.spiral, pick(r.lateral, false, false), 0.05);
}

TEST(Modes, LongitudinalAndLateralDecoupleAtASymmetricTrim) {
  TrimRequest req;
  req.airspeed = 85.0;
  const auto& ac = b747();
  const auto& cfg = ac.configuration("approach_flaps20");
  const TrimResult t = trim(ac, cfg, req);
  const Linearization lin = jacobians(t.x, t.u, req.environment, ac, cfg);
  for (int lon : {kVx, kVy, kWz, kTheta})
    for (int lat : {kVz, kWx, kWy, kGamma}) {
      EXPECT_NEAR(lin.a(lon, lat), 0.0, 1e-12);
      EXPECT_NEAR(lin.a(lat, lon), 0.0, 1e-12);
    }
}

}  // namespace
