// docs/specification.md §13: the pilot takes over — the moment and the controls at it — and the takeover study: the
// anthropocentric autoland (flying the pilot's own flare) against a conventional one (15 m, R2), the same pilot taking
// over all along the approach (deploy/scenarios/takeover_study.yaml, docs/pilot-landing.md).
#include <gtest/gtest.h>

#include "landsim/sim/desired_trajectory.hpp"

#include <cstdio>
#include <map>

#include "landsim/sim/takeover_study.hpp"

using namespace landsim;

namespace {

sim::Scenario study_scenario() {
  return sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/takeover_study.yaml");
}

}  // namespace

TEST(Takeover, ThePilotFliesFromTheTakeoverOnAndTheThrottleLeverDoesNotJump) {
  sim::Scenario s = study_scenario();
  s.vehicles.resize(1);
  s.vehicles[0].takeover = sim::Takeover{};
  s.vehicles[0].takeover->time = 190.0;
  std::vector<sim::Sample> samples;
  sim::run_in_process(s, [&](const sim::Sample& x) { samples.push_back(x); }, sim::desired_trajectory_solver(s));
  std::size_t first = 0;
  while (first < samples.size() && !samples[first].pilot_engaged) ++first;
  ASSERT_LT(first, samples.size());
  EXPECT_NEAR(samples[first].t, 190.0, 1e-9);
  for (std::size_t k = first; k < samples.size(); ++k) EXPECT_TRUE(samples[k].pilot_engaged);
  EXPECT_LT(std::abs(samples[first].u[kThrottle] - samples[first - 1].u[kThrottle]), 0.01);
}

TEST(Takeover, TheAnthropocentricAutolandLeavesTheSmallerTransientsAndLandsAfterEveryTakeoverOnTheGlideslope) {
  const sim::Scenario s = study_scenario();
  const auto outcomes = sim::takeover_study(s, sim::standard_takeover_points(32.4));
  std::map<std::string, std::map<std::string, sim::TakeoverOutcome>> by;  // variant → point → outcome
  for (const auto& o : outcomes) {
    by[o.variant][o.point] = o;
    std::printf("%-16s %-24s h %6.1f m  max ΔδB %.3f deg  max Δh %.2f m  %s\n", o.variant.c_str(), o.point.c_str(),
                o.gear_height, o.max_elevator_difference / units::kDeg, o.max_height_difference,
                o.end == sim::EndReason::kTouchdown
                    ? (o.touchdown.within_tolerances() ? "within" : o.touchdown.violations.front().c_str())
                    : "no touchdown");
  }
  ASSERT_EQ(by.size(), 2u);
  for (const char* p : {"glideslope 150 m", "glideslope 60 m", "pilot's flare height", "autoland's flare start",
                        "flare 10 m", "flare 5 m"}) {
    const auto& a = by["anthropocentric"][p];
    EXPECT_TRUE(a.took_over) << p;
    EXPECT_EQ(a.end, sim::EndReason::kTouchdown) << p;
    EXPECT_TRUE(a.touchdown.within_tolerances()) << p;
  }
  // Issue 17: taking over at the capture, the compensatory pilot departs from the anthropocentric aircraft's
  // automatic landing by 41 m within 10 s; flying his §11 regulator from that state he stays within 2 m of it — the
  // autoland was flying his own path. (What follows the regulator's 30 s, the compensatory pilot from the speed the
  // plan leaves, does not land within the tolerances: docs/pilot-landing.md; not asserted either way.)
  const auto& compensatory = by["anthropocentric"]["glideslope capture"];
  const auto& regulator = by["anthropocentric"]["glideslope capture, §11 regulator"];
  ASSERT_TRUE(regulator.took_over);
  EXPECT_EQ(regulator.time, compensatory.time);
  EXPECT_FALSE(compensatory.end == sim::EndReason::kTouchdown && compensatory.touchdown.within_tolerances());
  EXPECT_LT(regulator.max_height_difference, 2.0);
  EXPECT_LT(regulator.max_height_difference, 0.1 * compensatory.max_height_difference);
  // In the flare — where the two autolands differ — the pilot's elevator departs less from the anthropocentric one.
  for (const char* p : {"pilot's flare height", "autoland's flare start", "flare 10 m", "flare 5 m"})
    EXPECT_LT(by["anthropocentric"][p].max_elevator_difference, by["conventional"][p].max_elevator_difference) << p;
}

// Issue 17, `flare_shape: pilot_path`: the anthropocentric autoland flying the pilot's flare path instead of [A]'s
// exponential through his H_opt and touchdown sink. A takeover in the flare then departs from the automatic
// landing by a fraction of the elevator and height (docs/pilot-landing.md "The flare along the pilot's path"); its
// own touchdown is harder than his (the Vy loop lags the path's round-out), asserted still within the tolerances.
TEST(Takeover, AlongThePilotsFlarePathATakeoverInTheFlareDepartsLessThanFromTheExponential) {
  sim::Scenario s = study_scenario();
  s.vehicles.resize(1);  // the anthropocentric vehicle, once with each flare shape
  s.vehicles.push_back(s.vehicles.front());
  s.vehicles[1].name = "pilot's path";
  s.vehicles[1].id = 2;
  s.vehicles[1].pilot_flare_path = true;
  const std::vector<sim::TakeoverPoint> all = sim::standard_takeover_points(32.4);
  std::vector<sim::TakeoverPoint> flare;
  for (const auto& p : all)
    if (p.name == "pilot's flare height" || p.name == "flare 10 m" || p.name == "flare 5 m") flare.push_back(p);
  ASSERT_EQ(flare.size(), 3u);
  std::map<std::string, std::map<std::string, sim::TakeoverOutcome>> by;
  for (const auto& o : sim::takeover_study(s, flare)) {
    by[o.variant][o.point] = o;
    std::printf("%-16s %-22s max ΔδB %.3f deg  max Δh %.2f m  touchdown %.0f m, %.2f m/s\n", o.variant.c_str(),
                o.point.c_str(), o.max_elevator_difference / units::kDeg, o.max_height_difference,
                o.touchdown.past_threshold, o.touchdown.sink_rate);
  }
  for (const auto& p : flare) {
    const auto& path = by["pilot's path"][p.name];
    const auto& exponential = by["anthropocentric"][p.name];
    ASSERT_TRUE(path.took_over && path.end == sim::EndReason::kTouchdown) << p.name;
    EXPECT_TRUE(path.touchdown.within_tolerances()) << p.name;
    EXPECT_LT(path.max_elevator_difference, 0.5 * exponential.max_elevator_difference) << p.name;
    EXPECT_LT(path.max_height_difference, 0.5 * exponential.max_height_difference) << p.name;
  }
  // The automatic landings themselves, without a takeover.
  s.end_time = 300;
  const sim::RunResult r = sim::run_in_process(s, [](const sim::Sample&) {}, sim::desired_trajectory_solver(s));
  for (const auto& v : r.vehicles) {
    const sim::TouchdownReport t = sim::evaluate_touchdown(v.landing, s.tolerances);
    std::printf("%-16s automatic: %.0f m past the threshold, %.2f m/s\n", s.vehicle(v.vehicle).name.c_str(),
                t.past_threshold, t.sink_rate);
    EXPECT_TRUE(t.within_tolerances()) << s.vehicle(v.vehicle).name;
  }
}
