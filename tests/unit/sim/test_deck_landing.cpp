// The landing on the moving deck (docs/ship-landing.md): the deck's axes, and deploy/scenarios/ship_landing.yaml
// flown in-process — onto the ship's line by the minimum-time program of docs/specification.md §14, then the autoland
// in the deck's axes. With LANDSIM_DECK_LANDING_CSV set, every vehicle's track (world and deck axes) and the ship's go
// to that file (docs/tools/plot_ship_landing.py).
#include <gtest/gtest.h>

#include "landsim/sim/desired_trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>

#include "landsim/core/rotation.hpp"
#include "landsim/core/units.hpp"
#include "landsim/ship/deck_axes.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/runner.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

using namespace landsim;

TEST(DeckAxes, PositionVelocityAndHeadingRelativeToTheMovingLine) {
  ship::ShipParameters p;
  p.start = {1000.0, 0.0, 500.0};
  p.course = 20.0 * units::kDeg;  // nose left of the world X axis
  p.speed = 10.0;
  p.approach_bearing = 10.0 * units::kDeg;
  const ship::ShipState ship = ship::ship_state(p, 5.0);
  const double psi = 30.0 * units::kDeg;  // the line's heading
  const Eigen::Vector3d along(std::cos(psi), 0.0, -std::sin(psi)), right(std::sin(psi), 0.0, std::cos(psi));
  // 2 km behind the touchdown point on the line, 40 m right of it, 300 m up, flying 70 m/s along the line.
  const Eigen::Vector3d position = ship.touchdown_point - 2000.0 * along + 40.0 * right + Eigen::Vector3d(0, 300, 0);
  const ship::DeckRelative d = ship::deck_relative(ship, position, 70.0 * along, psi + 0.1);
  EXPECT_NEAR(d.position.x(), -2000.0, 1e-9);
  EXPECT_NEAR(d.position.y(), 300.0, 1e-9);
  EXPECT_NEAR(d.position.z(), 40.0, 1e-9);
  // The ship's 10 m/s are on its course, 10° off the line: 9.85 m/s of it along, 1.74 m/s to the line's right.
  EXPECT_NEAR(d.velocity.x(), 70.0 - 10.0 * std::cos(10.0 * units::kDeg), 1e-9);
  EXPECT_NEAR(d.velocity.z(), -10.0 * std::sin(10.0 * units::kDeg), 1e-9);
  EXPECT_NEAR(d.heading, 0.1, 1e-12);
  EXPECT_NEAR(ship::deck_relative(ship, position, Eigen::Vector3d::Zero(), psi + 4.0).heading, 4.0 - 2 * M_PI, 1e-12);
}

namespace {

// Where each vehicle's |Z| < 15 m on the deck's axes began to hold for good (deck X, m).
std::map<int, double> joined_at(const sim::Scenario& s) {
  std::map<int, double> at;
  sim::run_in_process(s, [&](const sim::Sample& x) {
    const sim::Sample d = sim::in_landing_axes(s, s.vehicle(x.vehicle), x);
    if (std::abs(d.x[kZg]) >= 15.0) at.erase(x.vehicle);
    else if (!at.count(x.vehicle)) at[x.vehicle] = d.x[kXg];
  }, sim::desired_trajectory_solver(s));
  return at;
}

}  // namespace

// [S] (13), x_m ≤ x_r: the last variant starts 10 km behind the ship; without X_r its program joins the line 8 km
// behind the touchdown point; with X_r = −9 km it goes round and joins behind that.
TEST(DeckLanding, TheAlongLimitMakesTheProgramJoinTheLineBehindIt) {
  sim::Scenario s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/ship_landing.yaml");
  sim::Vehicle v = s.vehicles.back();
  s.vehicles = {v};
  const double limited = joined_at(s).at(v.id);
  s.vehicles.front().ship_approach->along_limit = std::numeric_limits<double>::infinity();
  const double free = joined_at(s).at(v.id);
  std::printf("%s: on the line from X = %.0f m with X_r = -9 km, %.0f m without\n", v.name.c_str(), limited, free);
  EXPECT_LT(limited, -9000.0);
  EXPECT_GT(free, limited + 2000.0);
}

TEST(DeckLanding, EveryVariantJoinsTheLineBehindTheShipAndLandsOnTheDeck) {
  const sim::Scenario s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/ship_landing.yaml");
  std::map<int, double> joined_at;  // deck X where |Z| < 15 m began to hold for good
  std::map<int, Controls> last_u, largest_step;  // the largest control step from frame to frame, before the glideslope
  std::ofstream csv;
  if (const char* path = std::getenv("LANDSIM_DECK_LANDING_CSV"))
    csv.open(path), csv << "vehicle,t,x,z,ship_x,ship_z,deck_x,height,deck_z,sink,airspeed\n";
  const sim::RunResult r = sim::run_in_process(s, [&](const sim::Sample& x) {
    const sim::Sample d = sim::in_landing_axes(s, s.vehicle(x.vehicle), x);
    if (csv.is_open() && x.step % 50 == 0) {
      const Eigen::Vector3d ship = ship::ship_state(*s.ship, x.t).touchdown_point;
      csv << '"' << s.vehicle(x.vehicle).name << "\"," << x.t << ',' << x.x[kXg] << ',' << x.x[kZg] << ',' << ship.x()
          << ',' << ship.z() << ',' << d.x[kXg] << ',' << x.gear_height << ',' << d.x[kZg] << ',' << -x.climb_rate << ','
          << x.airspeed << '\n';
    }
    if (last_u.count(x.vehicle) && d.x[kXg] < -6500.0) {  // the program, the hand-over, the line (not the capture)
      Controls& m = largest_step.try_emplace(x.vehicle, Controls::Zero()).first->second;
      m = m.cwiseMax((x.u - last_u.at(x.vehicle)).cwiseAbs());
    }
    last_u[x.vehicle] = x.u;
    if (std::abs(d.x[kZg]) >= 15.0) joined_at.erase(x.vehicle);
    else if (!joined_at.count(x.vehicle)) joined_at[x.vehicle] = d.x[kXg];
  }, sim::desired_trajectory_solver(s));
  for (const auto& v : r.vehicles) {
    const sim::Vehicle& vehicle = s.vehicle(v.vehicle);
    ASSERT_EQ(v.reason, sim::EndReason::kTouchdown) << vehicle.name << ": " << v.message;
    const sim::TouchdownReport t = sim::evaluate_touchdown(sim::in_landing_axes(s, vehicle, v.last), s.tolerances);
    const double ship_moved = (ship::ship_state(*s.ship, v.last.t).touchdown_point - s.ship->start).norm();
    std::printf("%-26s on the line from X = %.0f m; touchdown t %.1f s, %.1f m past the deck's threshold, Z %.2f m, "
                "sink %.2f m/s, V %.1f m/s, pitch %.1f deg, heading %.2f deg (the ship moved %.0f m)\n",
                vehicle.name.c_str(), joined_at.at(v.vehicle), v.last.t, t.past_threshold, t.lateral, t.sink_rate,
                t.airspeed, t.pitch / units::kDeg, t.heading_error / units::kDeg, ship_moved);
    for (const auto& line : t.violations) ADD_FAILURE() << vehicle.name << ": " << line;
    // Joined before X_r (−9 km) less the final turn's overshoot, so that the glideslope is met from below.
    EXPECT_LT(joined_at.at(v.vehicle), -8000.0) << vehicle.name;
    EXPECT_LT(std::abs(t.lateral), 2.0) << vehicle.name;
    EXPECT_LT(std::abs(t.heading_error), 1.0 * units::kDeg) << vehicle.name;  // the wind is down the deck
    EXPECT_GT(ship_moved, 3000.0) << vehicle.name;  // the deck is not where it was: the axes matter
    // The hand-over from the ship approach to the autoland is bumpless: no control steps more than the bank
    // program's own reversals make it (aileron 0.72°) from one frame to the next.
    const Controls& step = largest_step.at(v.vehicle);
    std::printf("    largest step per frame before the glideslope: dT %.4f, dB %.3f deg, dH %.3f deg, dA %.3f deg\n",
                step[kThrottle], step[kElevator] / units::kDeg, step[kRudder] / units::kDeg, step[kAileron] / units::kDeg);
    EXPECT_LT(step[kThrottle], 0.005) << vehicle.name;
    EXPECT_LT(step[kElevator], 0.1 * units::kDeg) << vehicle.name;
    EXPECT_LT(step[kRudder], 0.5 * units::kDeg) << vehicle.name;
    EXPECT_LT(step[kAileron], 1.0 * units::kDeg) << vehicle.name;
  }
}

// A takeover comes due only once the autoland flies: the ship approach has no manual phase of its own.
TEST(DeckLanding, ATakeoverBeforeTheHandOverWaitsForIt) {
  sim::Scenario s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/ship_landing.yaml");
  sim::Vehicle v = s.vehicles.back();
  v.takeover = sim::Takeover{};
  v.takeover->time = 1.0;
  s.vehicles = {v};
  s.end_time = 200.0;
  std::optional<sim::Sample> first_engaged;
  sim::run_in_process(s, [&](const sim::Sample& x) {
    if (x.pilot_engaged && !first_engaged) first_engaged = sim::in_landing_axes(s, s.vehicle(x.vehicle), x);
  }, sim::desired_trajectory_solver(s));
  ASSERT_TRUE(first_engaged.has_value());
  std::printf("the pilot takes over at t = %.1f s, Z %.1f m, bank %.2f deg\n", first_engaged->t, first_engaged->x[kZg],
              first_engaged->x[kGamma] / units::kDeg);
  EXPECT_GT(first_engaged->t, 30.0);
  EXPECT_LT(std::abs(first_engaged->x[kZg]), 30.0);               // on the line, the tracking law settling
  EXPECT_LT(std::abs(first_engaged->x[kGamma]), 2.0 * units::kDeg);  // wings level: the hand-over's condition
}

// Issue 17 (docs/ship-landing.md "Deck motion"): deploy/scenarios/ship_landing_sea_state_4.yaml — the same three
// landings on a deck heaving and pitching in sea state 4. Each touchdown is found on the moving deck's surface
// (the gear at the deck's height under the aircraft, not at the sea's mean level) and judged against it: the sink
// rate relative to the deck, the pitch to it.
TEST(DeckLanding, InSeaStateFourEachTouchdownIsOnTheMovingDeck) {
  const sim::Scenario s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/ship_landing_sea_state_4.yaml");
  ASSERT_TRUE(s.ship && s.ship->motion);
  const sim::RunResult r = sim::run_in_process(s, [](const sim::Sample&) {}, sim::desired_trajectory_solver(s));
  double largest_deck = 0;
  for (const auto& v : r.vehicles) {
    const sim::Vehicle& vehicle = s.vehicle(v.vehicle);
    ASSERT_EQ(v.reason, sim::EndReason::kTouchdown) << vehicle.name << ": " << v.message;
    const ship::ShipState ship = ship::ship_state(*s.ship, v.last.t);
    const Eigen::Vector3d under(v.last.x[kXg], 0.0, v.last.x[kZg]);
    ASSERT_TRUE(ship::over_deck(ship, under, s.tolerances.threshold_x)) << vehicle.name;
    const double deck = ship::deck_height(ship, under);
    largest_deck = std::max(largest_deck, std::abs(deck));
    EXPECT_NEAR(v.last.gear_height, deck, 0.01) << vehicle.name << ": the gear met the deck's surface";
    const sim::TouchdownReport t = sim::evaluate_touchdown(v.landing, s.tolerances);
    // The run carries the ship's state of the touchdown frame's start over the frame at its rates (ship::advanced):
    // the deck's climb rate within its acceleration times 10 ms of the exact one.
    EXPECT_NEAR(t.sink_rate, -v.last.climb_rate + ship::deck_climb_rate(ship, under), 0.005) << vehicle.name;
    EXPECT_NEAR(t.pitch, v.last.x[kTheta] - ship::deck_slope_along(ship, ship.approach_heading), 1e-6) << vehicle.name;
    std::printf("%-26s deck %+.3f m (climbing %+.3f m/s, pitch %+.2f deg along the line) under the gear; sink %.2f m/s "
                "relative, %.2f over the sea; pitch %.1f deg to the deck; %.1f m past the ramp\n",
                vehicle.name.c_str(), deck, ship::deck_climb_rate(ship, under),
                ship::deck_slope_along(ship, ship.approach_heading) / units::kDeg, t.sink_rate, -v.last.climb_rate,
                t.pitch / units::kDeg, t.past_threshold);
    for (const auto& line : t.violations) ADD_FAILURE() << vehicle.name << ": " << line;
  }
  EXPECT_GT(largest_deck, 0.05) << "the deck hardly moved: the test proves nothing";
}
