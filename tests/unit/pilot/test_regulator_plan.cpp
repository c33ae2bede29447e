// Issue 17: the §11 regulator's plan as the pilot flies it — piecewise linear between its nodes over its horizon
// after the takeover's time, held at the ends.
#include <gtest/gtest.h>

#include "landsim/pilot/regulator_plan.hpp"

using namespace landsim;

TEST(RegulatorPlan, IsLinearBetweenItsNodesFromTheTakeoverAndHeldAtTheEnds) {
  pilot::RegulatorPlan p{100.0, 30.0, {Controls(0.1, 0.0, 0.0, 0.0), Controls(0.3, 0.02, 0.0, -0.1),
                                       Controls(0.2, 0.04, 0.01, 0.1)}, true};
  EXPECT_TRUE(p.covers(100.0));
  EXPECT_TRUE(p.covers(130.0));
  EXPECT_FALSE(p.covers(99.99));
  EXPECT_FALSE(p.covers(130.01));
  EXPECT_TRUE(p.at(100.0).isApprox(p.nodes[0]));
  EXPECT_TRUE(p.at(115.0).isApprox(p.nodes[1]));
  EXPECT_TRUE(p.at(107.5).isApprox(0.5 * (p.nodes[0] + p.nodes[1])));
  EXPECT_TRUE(p.at(130.0).isApprox(p.nodes[2]));
  EXPECT_TRUE(p.at(200.0).isApprox(p.nodes[2]));
  EXPECT_TRUE(p.at(0.0).isApprox(p.nodes[0]));
  p.nodes.resize(1);
  EXPECT_THROW(p.at(110.0), std::logic_error);
}
