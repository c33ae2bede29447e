// The autopilot holds fly the nonlinear 747 (docs/autopilot-holds.md): altitude, airspeed and heading captures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "landsim/airframe/trim.hpp"
#include "landsim/core/units.hpp"
#include "landsim/sim/runner.hpp"

using namespace landsim;

namespace {

// Level flight at 300 m, 80 m/s, approach flaps, still air, with the holds given.
sim::Scenario level_flight(control::HoldTargets targets, double seconds) {
  sim::Scenario s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/default.yaml");
  s.atmosphere = atmosphere::Atmosphere{};
  sim::Vehicle& v = s.vehicles.front();
  v.configuration = "approach_flaps20";
  airframe::TrimRequest req;
  req.airspeed = 80;
  req.height = 300;
  req.x = -20000;
  const auto t = airframe::trim(s.aircraft, s.config(v), req);
  v.initial_state = t.x;
  v.initial_controls = t.u;
  v.trim.reset();  // a given state (a trim request would be flown in the scenario's air)
  v.autopilot = targets;
  s.end_time = seconds;
  return s;
}

std::vector<sim::Sample> fly(const sim::Scenario& s) {
  std::vector<sim::Sample> out;
  const auto r = sim::run_in_process(s, [&](const sim::Sample& x) { out.push_back(x); });
  EXPECT_FALSE(r.diverged()) << r.vehicles.front().message;
  return out;
}

TEST(Holds, AltitudeStepOf30MetresWithSpeedHeld) {
  control::HoldTargets t;
  t.altitude = 330;
  t.airspeed = 80;
  const auto r = fly(level_flight(t, 90));
  double peak = 0, worst_speed = 0;
  for (const auto& x : r) {
    peak = std::max(peak, x.x[kYg]);
    worst_speed = std::max(worst_speed, std::abs(x.airspeed - 80));
  }
  EXPECT_NEAR(r.back().x[kYg], 330, 1.0);
  EXPECT_LT(peak - 330, 1.0);  // overshoot under 3 %
  EXPECT_LT(worst_speed, 2.5);
}

TEST(Holds, AirspeedStepOf5MetresPerSecondAtConstantAltitude) {
  control::HoldTargets t;
  t.altitude = 300;
  t.airspeed = 85;
  const auto r = fly(level_flight(t, 120));
  double worst_height = 0;
  for (const auto& x : r) worst_height = std::max(worst_height, std::abs(x.x[kYg] - 300));
  EXPECT_NEAR(r.back().airspeed, 85, 0.3);
  EXPECT_LT(worst_height, 5.0);
}

TEST(Holds, HeadingChangeOf30DegreesWingsLevelAfter) {
  control::HoldTargets t;
  t.altitude = 300;
  t.airspeed = 80;
  t.heading = 30 * units::kDeg;  // a turn to the left
  t.lateral = true;
  const auto r = fly(level_flight(t, 90));
  double max_bank = 0;
  for (const auto& x : r) max_bank = std::max(max_bank, std::abs(x.x[kGamma]));
  EXPECT_NEAR(r.back().x[kPsi], 30 * units::kDeg, 0.5 * units::kDeg);
  EXPECT_NEAR(r.back().x[kGamma], 0.0, 0.5 * units::kDeg);
  EXPECT_LE(max_bank, 0.44 + 0.02);  // the bank-command limit, 25°
  EXPECT_LT(r[r.size() / 4].x[kGamma], 0.0);  // left turn: left wing down
  EXPECT_LT(std::abs(r.back().x[kYg] - 300), 10.0);
}

TEST(Holds, AltitudeHeldInModerateTurbulence) {
  control::HoldTargets t;
  t.altitude = 300;
  t.airspeed = 80;
  t.lateral = true;
  t.heading = 0;
  sim::Scenario s = level_flight(t, 120);
  s.atmosphere.wind = atmosphere::WindField({}, atmosphere::DrydenField(5, 30 * units::kKnot), {});
  const auto r = fly(s);
  double worst = 0;
  for (const auto& x : r) worst = std::max(worst, std::abs(x.x[kYg] - 300));
  EXPECT_LT(worst, 20.0);
}

}  // namespace
