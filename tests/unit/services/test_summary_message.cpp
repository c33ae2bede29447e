// The Summary pair (services/common/summary_message.hpp): a finished vehicle's result as the recorder sends it and as
// the orchestrator rebuilds it — every figure the message carries comes back bit for bit, the rest as zero.
#include <gtest/gtest.h>

#include <cmath>

#include "summary_message.hpp"

using namespace landsim;

namespace {

double odd(int i) { return std::nextafter(1.0 / 7.0 + i, 1e9) * (i % 2 ? -1.0 : 1.0); }

TEST(SummaryMessage, AResultGoesThereAndBackWithEveryFigureItCarries) {
  sim::VehicleResult r;
  r.vehicle = 12;
  r.reason = sim::EndReason::kTouchdown;
  r.message = "touched down";
  r.last.t = 61.5;
  for (int i = 0; i < kStateSize; ++i) r.last.x[i] = odd(i);
  r.last.climb_rate = odd(20);
  r.last.airspeed = odd(21);
  r.landing = r.last;
  for (int i = 0; i < kStateSize; ++i) r.landing.x[i] = odd(30 + i);
  r.landing.climb_rate = odd(50);
  r.approach = {odd(60), odd(61), odd(62), 3};

  const auto m = services::summary_message(12, "anthropocentric", r);
  EXPECT_EQ(m.vehicle(), 12u);
  EXPECT_EQ(m.name().to_string(), "anthropocentric");
  const sim::VehicleResult back = services::result_of(m);
  EXPECT_EQ(back.vehicle, 12);
  EXPECT_EQ(back.reason, r.reason);
  EXPECT_EQ(back.message, r.message);
  EXPECT_EQ(back.last.t, r.last.t);
  for (int i : {kXg, kYg, kZg, kTheta, kGamma, kPsi}) {
    EXPECT_EQ(back.last.x[i], r.last.x[i]) << "last, state " << i;
    if (i != kGamma) EXPECT_EQ(back.landing.x[i], r.landing.x[i]) << "landing, state " << i;
  }
  EXPECT_EQ(back.last.x[kVx], 0.0) << "not carried";
  EXPECT_EQ(back.last.climb_rate, r.last.climb_rate);
  EXPECT_EQ(back.last.airspeed, r.last.airspeed);
  EXPECT_EQ(back.landing.climb_rate, r.landing.climb_rate);
  EXPECT_EQ(back.approach.peak_load_factor, r.approach.peak_load_factor);
  EXPECT_EQ(back.approach.max_glideslope_deviation, r.approach.max_glideslope_deviation);
  EXPECT_EQ(back.approach.max_lateral_deviation, r.approach.max_lateral_deviation);
  EXPECT_EQ(back.approach.bank_limit_exceedances, 3);
}

TEST(SummaryMessage, ALongNameIsCutToTheTopicsBound) {
  const auto m = services::summary_message(1, std::string(100, 'v'), sim::VehicleResult{});
  EXPECT_EQ(m.name().to_string().size(), 64u);
}

}  // namespace
