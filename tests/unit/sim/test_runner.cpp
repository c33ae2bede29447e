// The in-process runner: a trimmed descent holds its path, H1 integrates sanely, runs are bit-reproducible,
// touchdown ends a run, a diverging state stops it with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "landsim/airframe/trim.hpp"
#include "landsim/core/units.hpp"
#include "landsim/sim/runner.hpp"

using namespace landsim;

namespace {

sim::Scenario scenario(const char* name) {
  return sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/" + name);
}

// Retrims the scenario's (first) vehicle.
void retrim(sim::Scenario& s, airframe::TrimRequest req) {
  sim::Vehicle& v = s.vehicles.front();
  const auto t = airframe::trim(s.aircraft, s.config(v), req);
  v.initial_state = t.x;
  v.initial_controls = t.u;
  v.trim.reset();  // a given state (a trim request would be flown in the scenario's air)
  v.trim = req;
}

// The default scenario retrimmed in still air.
sim::Scenario calm_descent(double height,
                           atmosphere::DensityModel density = atmosphere::DensityModel::kSeedLaw) {
  sim::Scenario s = scenario("default.yaml");
  s.atmosphere = atmosphere::Atmosphere{};
  s.atmosphere.density_model = density;
  airframe::TrimRequest req = *s.vehicles.front().trim;
  req.environment = {};
  req.environment.density = density;
  req.height = height;
  retrim(s, req);
  return s;
}

// The samples of the scenario's single vehicle.
std::vector<sim::Sample> record(const sim::Scenario& s, sim::VehicleResult* result = nullptr) {
  std::vector<sim::Sample> out;
  const auto r = sim::run_in_process(s, [&](const sim::Sample& x) { out.push_back(x); });
  if (result) *result = r.vehicles.front();
  return out;
}

double flight_path(const sim::Sample& s) { return std::asin(s.climb_rate / s.x.head<3>().norm()); }

struct Drift {
  double path_deg = 0, speed = 0;
};

Drift drift_of_descent(atmosphere::DensityModel density) {
  sim::Scenario s = calm_descent(300.0, density);
  s.end_time = 40.0;  // 110 m of descent
  sim::VehicleResult r;
  const auto samples = record(s, &r);
  EXPECT_EQ(r.reason, sim::EndReason::kEndTime);
  EXPECT_NEAR(samples.back().x[kZg], 0.0, 1e-9);  // no lateral motion from a symmetric trim
  Drift d;
  for (const auto& x : samples) {
    d.path_deg = std::max(d.path_deg, std::abs(flight_path(x) + 3.0 * units::kDeg) / units::kDeg);
    d.speed = std::max(d.speed, std::abs(x.airspeed - samples.front().airspeed));
  }
  return d;
}

TEST(Runner, ATrimmedDescentHoldsItsFlightPathInStillAir) {
  // Without a density gradient the trimmed descent is an equilibrium: it holds to integration round-off.
  const Drift exact = drift_of_descent(atmosphere::DensityModel::kConstant);
  EXPECT_LT(exact.path_deg, 1e-6);
  EXPECT_LT(exact.speed, 1e-6);
  // With the seed's density law the air thickens by 1.1 % over the 110 m: lift and thrust grow, the aircraft
  // settles towards a 0.55 % lower trim speed through a lightly damped phugoid (docs/validation-airframe.md).
  const Drift seed = drift_of_descent(atmosphere::DensityModel::kSeedLaw);
  EXPECT_LT(seed.path_deg, 0.2);
  EXPECT_LT(seed.speed, 0.6);
}

TEST(Runner, SeedPointH1IntegratesInsideTheValidityRange) {
  const sim::Scenario s = scenario("h1.yaml");
  // The scenario's elevator is our own trim elevator at H1's airspeed and height.
  const sim::Vehicle& v = s.vehicles.front();
  airframe::TrimRequest req;
  req.airspeed = v.initial_state.head<3>().norm();
  req.height = v.initial_state[kYg];
  EXPECT_NEAR(v.initial_controls[kElevator], airframe::trim(s.aircraft, s.config(v), req).u[kElevator], 2e-4);
  sim::VehicleResult r;
  const auto samples = record(s, &r);
  EXPECT_EQ(r.reason, sim::EndReason::kEndTime) << r.message;
  EXPECT_NEAR(samples.back().t, 60.0, 1e-9);
  for (const auto& x : samples) {
    ASSERT_TRUE(x.x.allFinite());
    EXPECT_LT(x.normal_load_factor, 2.5);  // the transport-category limit load factor
  }
}

TEST(Runner, SeedPointH1WithTheSeedsOwnElevatorLeavesTheDataAfterSixteenSeconds) {
  // δB = −0.08905 rad trims the seed's aircraft; on the 747 it pulls α past 15° (shown, not hidden).
  sim::VehicleResult r;
  record(scenario("h1_seed_elevator.yaml"), &r);
  ASSERT_EQ(r.reason, sim::EndReason::kDiverged);
  EXPECT_NE(r.message.find("angle of attack"), std::string::npos) << r.message;
  EXPECT_GT(r.last.t, 15.0);
}

TEST(Runner, IsBitReproducible) {
  sim::Scenario s = scenario("default.yaml");
  s.end_time = 20.0;
  const auto a = record(s), b = record(s);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].x, b[i].x) << "row " << i;
}

TEST(Runner, TouchdownEndsTheRunWithTheGearOnTheGround) {
  sim::VehicleResult r;
  const auto samples = record(calm_descent(60.0, atmosphere::DensityModel::kConstant), &r);
  ASSERT_EQ(r.reason, sim::EndReason::kTouchdown);
  EXPECT_NEAR(r.last.gear_height, 0.0, 1e-6);
  EXPECT_GT(samples[samples.size() - 2].gear_height, 0.0);
  // The unflared trimmed descent hits at its glide sink rate: V·sin 3°.
  EXPECT_NEAR(-r.last.climb_rate, r.last.airspeed * std::sin(3.0 * units::kDeg), 1e-6);
}

TEST(Runner, AScriptedElevatorStepPitchesTheNoseUp) {
  sim::Scenario s = calm_descent(300.0);
  s.end_time = 6.0;
  s.vehicles.front().script.times = {1.0, 1.2};
  s.vehicles.front().script.increments = {Controls::Zero(), Controls(0, -2 * units::kDeg, 0, 0)};
  const auto samples = record(s);
  EXPECT_GT(samples.back().x[kTheta] - samples.front().x[kTheta], 1.0 * units::kDeg);
  EXPECT_GT(samples.back().normal_load_factor, 1.0);
}

TEST(Runner, ADivergingStateStopsTheRunNamingWhatAndWhen) {
  sim::Scenario s = calm_descent(300.0);
  s.end_time = 60.0;
  s.vehicles.front().script.times = {1.0, 2.0};
  s.vehicles.front().script.increments = {Controls::Zero(), Controls(0, -15 * units::kDeg, 0, 0)};  // a violent pull-up
  sim::VehicleResult r;
  record(s, &r);
  ASSERT_EQ(r.reason, sim::EndReason::kDiverged);
  EXPECT_NE(r.message.find("angle of attack"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("vehicle 1"), std::string::npos) << r.message;
  EXPECT_LT(r.last.t, 60.0);
}

}  // namespace
