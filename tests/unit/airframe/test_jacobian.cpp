// Exact Jacobians (AutoDiff) against central finite differences (docs/specification.md §1).
#include <gtest/gtest.h>

#include "airframe/b747_fixture.hpp"
#include "landsim/airframe/jacobian.hpp"

#include <iostream>

using namespace landsim;
using namespace landsim::airframe;

namespace {

// Column by column: ‖exact − fd‖ / ‖exact‖ below rel. Prints the worst, for docs/validation-airframe.md.
void expect_close(const Linearization& exact, const Linearization& fd, double rel) {
  double worst = 0;
  const auto check = [&](const auto& e, const auto& f, std::string_view name) {
    const double err = (e - f).norm() / std::max(e.norm(), 1e-6);
    worst = std::max(worst, err);
    EXPECT_LT(err, rel) << "∂f/∂" << name;
  };
  for (int j = 0; j < kStateSize; ++j) check(exact.a.col(j), fd.a.col(j), kStateNames[j]);
  for (int j = 0; j < kControlSize; ++j) check(exact.b.col(j), fd.b.col(j), kControlNames[j]);
  std::cout << "  worst column relative difference " << worst << "\n";
}

class JacobianCase : public ::testing::TestWithParam<std::tuple<const char*, bool>> {};

TEST_P(JacobianCase, AutoDiffEqualsFiniteDifferences) {
  const auto& ac = b747();
  const auto& cfg = ac.configuration(std::get<0>(GetParam()));
  ModelOptions opt;
  opt.gyroscopic = std::get<1>(GetParam());
  Environment env;
  env.wind = {-6.0, 0.5, 4.0};
  Controls u;
  u << 0.4, 0.03, -0.02, 0.05;
  const State x = manoeuvring_state();
  expect_close(jacobians(x, u, env, ac, cfg, opt), finite_difference_jacobians(x, u, env, ac, cfg, opt), 1e-7);
}

INSTANTIATE_TEST_SUITE_P(B747, JacobianCase,
                         ::testing::Combine(::testing::Values("approach_flaps20", "landing_flaps30"),
                                            ::testing::Bool()));

TEST(Jacobian, ValuesOfTheDualPassEqualThePlainEvaluation) {
  const auto& ac = b747();
  const auto& cfg = ac.configuration("approach_flaps20");
  Environment env;
  Controls u;
  u << 0.3, 0.01, 0.0, 0.0;
  const State x = manoeuvring_state();
  const Linearization lin = jacobians(x, u, env, ac, cfg);
  // A directional derivative reproduces a small finite step to second order.
  State dx = State::Zero();
  dx[kVy] = 1e-4;
  dx[kWz] = 1e-5;
  const State f1 = derivative<double>(x + dx, u, env, ac, cfg), f0 = derivative<double>(x, u, env, ac, cfg);
  EXPECT_LT((f1 - f0 - lin.a * dx).norm(), 1e-8 * std::max(1.0, (f1 - f0).norm()) + 1e-10);
}

}  // namespace
