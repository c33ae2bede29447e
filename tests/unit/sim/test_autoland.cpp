// docs/specification.md §5–§7, §15: the full automatic landing of the nonlinear B747 — vectoring at 45°, localizer
// capture, glideslope capture and tracking, flare, touchdown — in calm air and in moderate turbulence, in-process.
// Touchdown tolerances: docs/specification.md §15's defaults (sim::TouchdownTolerances, docs/touchdown.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <utility>

#include "landsim/control/localizer_turn.hpp"
#include "landsim/core/units.hpp"
#include "landsim/sim/runner.hpp"
#include "landsim/sim/scenario.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

using namespace landsim;

namespace {

struct Landing {
  sim::VehicleResult result;
  double worst_lateral_after_gs = 0;  // |Z| on the glideslope below 300 m, m
  double peak_bank_below_100m = 0;
};

Landing land(const std::string& scenario) {
  const sim::Scenario s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/" + scenario);
  Landing l;
  const auto r = sim::run_in_process(s, [&](const sim::Sample& x) {
    if (x.x[kYg] < 300) l.worst_lateral_after_gs = std::max(l.worst_lateral_after_gs, std::abs(x.x[kZg]));
    if (x.gear_height < 100) l.peak_bank_below_100m = std::max(l.peak_bank_below_100m, std::abs(x.x[kGamma]));
  });
  l.result = r.vehicles.front();
  const auto& t = l.result.last;
  std::printf("%s: touchdown at t = %.1f s, X = %.1f m (%.0f m past the threshold), Z = %.2f m, sink %.2f m/s, "
              "V %.1f m/s, pitch %.2f deg, bank %.2f deg; |Z| below 300 m <= %.2f m; |bank| below 100 m <= %.2f deg\n",
              scenario.c_str(), t.t, t.x[kXg], t.x[kXg] + 300, t.x[kZg], -t.climb_rate, t.airspeed,
              t.x[kTheta] / units::kDeg, t.x[kGamma] / units::kDeg, l.worst_lateral_after_gs,
              l.peak_bank_below_100m / units::kDeg);
  return l;
}

void expect_within_tolerances(const Landing& l) {
  ASSERT_EQ(l.result.reason, sim::EndReason::kTouchdown) << l.result.message;
  const auto report = sim::evaluate_touchdown(l.result.last, {});  // docs/specification.md §15's defaults
  for (const auto& v : report.violations) ADD_FAILURE() << v;
  // docs/specification.md §7's bank limit near the ground: F(H) = 0.28·H + 2° at 15…100 m is at least 6.2°.
  EXPECT_LT(l.peak_bank_below_100m, 6.2 * units::kDeg);
}

}  // namespace

TEST(Autoland, CalmAir) {
  const Landing l = land("autoland.yaml");
  expect_within_tolerances(l);
  EXPECT_LT(-l.result.last.climb_rate, 1.5);
  EXPECT_LT(l.worst_lateral_after_gs, 1.0);
}

TEST(Autoland, ModerateTurbulence) { expect_within_tolerances(land("autoland_turbulence.yaml")); }

// docs/specification.md §10: the four flare thrust laws in the autoland's flare, calm air. The flare profile is the
// same; the thrust decides how much speed (and lift) the aircraft keeps, hence where and how hard it touches.
TEST(Autoland, FlareThrustLaws) {
  sim::Scenario s = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/autoland.yaml");
  const char* names[] = {"R1", "R2", "R3", "R4"};
  const control::FlareThrust laws[] = {control::FlareThrust::kR1, control::FlareThrust::kR2, control::FlareThrust::kR3,
                                       control::FlareThrust::kR4};
  double x_touchdown[4];
  for (int i = 0; i < 4; ++i) {
    s.vehicles.front().autoland->flare.thrust = laws[i];
    const auto r = sim::run_in_process(s, [](const sim::Sample&) {}).vehicles.front();
    ASSERT_EQ(r.reason, sim::EndReason::kTouchdown) << names[i];
    const auto& t = r.last;
    x_touchdown[i] = t.x[kXg];
    std::printf("flare thrust %s: touchdown %.0f m past the threshold, sink %.2f m/s, airspeed %.1f m/s, pitch %.2f deg\n",
                names[i], t.x[kXg] + 300, -t.climb_rate, t.airspeed, t.x[kTheta] / units::kDeg);
    EXPECT_LT(-t.climb_rate, 3.05) << names[i];
    EXPECT_GT(t.x[kXg] + 300, 61.0) << names[i];
  }
  EXPECT_LT(x_touchdown[2], x_touchdown[1]);  // idle (R3) lands shorter than the held thrust (R2)
}

// Issue 17: the localizer capture of the full autoland (landing flaps 30, 140 kt, the run's plant and air) over the
// grid — 15 km at 450 m and 10 km at 300 m, 30°…115°, calm air, moderate turbulence, ±10 m/s across the course —
// each vectored 20 s before its turn point. The overshoot: the largest DDM beyond the course after crossing it, down
// to 3 km before the aim point (the frames' localizer_ddm). Asserted on every capture, docs/specification.md §7: ≤ 0.1
// DDM; and in calm air and crosswind |γ| ≤ 30° (+1°), |ωx| ≤ 6°/s, |ω̇x| ≤ 3°/s²; every figure printed
// (docs/autopilot-design.md "The capture grid of the full autoland"). With LANDSIM_CAPTURE_GRID_CSV set, every track (a
// row a second) goes to that file (docs/tools/plot_capture_grid.py; `make docs-plots`).
TEST(Autoland, TheLocalizerCaptureGrid) {
  const double v = 140 * units::kKnot, deg = units::kDeg;
  double worst_15km = 0, worst = 0;
  int over = 0;
  for (const auto& [distance, height] : {std::pair{15000.0, 450.0}, std::pair{10000.0, 300.0}})
    for (const char* air : {"calm", "moderate turbulence", "10 m/s across", "-10 m/s across"})
      for (double a : {30.0, 45.0, 60.0, 90.0, 115.0}) {
        const std::string which(air);
        std::string atmosphere = "atmosphere:\n  density: seed_law\n";
        if (which == "moderate turbulence") atmosphere += "  turbulence: {intensity: moderate, seed: 11, modes: 256}\n";
        // runway heading 90°: +Z (right of the approach) is south, a wind from 0° blows towards it
        if (which == "10 m/s across") atmosphere += "  wind: {speed: 10 m/s, direction: 0 deg, convention: meteorological}\n";
        if (which == "-10 m/s across") atmosphere += "  wind: {speed: 10 m/s, direction: 180 deg, convention: meteorological}\n";
        const double z0 = -(landsim::control::turn_start_offset(v, -a * deg).total() + 20 * v * std::sin(a * deg));
        const std::string text =
            "description: localizer capture grid\naircraft: " + std::string(LANDSIM_SOURCE_DIR) +
            "/deploy/aircraft/b747-100.yaml\nconfiguration: landing_flaps30\nframe: 0.01 s\nrunway_heading: 90 deg\n" +
            atmosphere + "initial:\n  trim: {airspeed: 140 kt, height: " + std::to_string(height) +
            " m, x: " + std::to_string(-distance) + " m, z: " + std::to_string(z0) + " m, heading: " + std::to_string(-a) +
            " deg}\nautoland: {vectoring_heading: " + std::to_string(-a) + " deg, altitude: " + std::to_string(height) +
            " m, airspeed: 140 kt, flare_height: 15 m}\nend: {time: 400 s, touchdown: true}\n";
        const std::string path = ::testing::TempDir() + "/capture_grid.yaml";
        std::ofstream(path) << text;
        double overshoot = 0, max_bank = 0, max_roll_rate = 0, max_roll_acceleration = 0;
        std::optional<double> last_roll_rate;
        bool crossed = false;
        const char* tracks = std::getenv("LANDSIM_CAPTURE_GRID_CSV");
        std::ofstream csv;
        if (tracks != nullptr) {
          csv.open(tracks, std::ios::app);
          if (csv.tellp() == 0) csv << "distance,air,intercept_deg,t,x,z,localizer_ddm\n";
        }
        sim::run_in_process(sim::load_scenario(path), [&](const sim::Sample& x) {
          if (x.x[kXg] > -3000) return;
          if (csv.is_open() && x.step % 100 == 0)
            csv << distance << ',' << air << ',' << a << ',' << x.t << ',' << x.x[kXg] << ',' << x.x[kZg] << ','
                << x.localizer_ddm << '\n';
          crossed = crossed || x.x[kZg] > 0;
          if (crossed) overshoot = std::max(overshoot, x.localizer_ddm);
          max_bank = std::max(max_bank, std::abs(x.x[kGamma]));
          max_roll_rate = std::max(max_roll_rate, std::abs(x.x[kWx]));
          if (last_roll_rate)  // the frame is 0.01 s
            max_roll_acceleration = std::max(max_roll_acceleration, std::abs(x.x[kWx] - *last_roll_rate) / 0.01);
          last_roll_rate = x.x[kWx];
        });
        std::printf("%2.0f km  %-20s %5.0f°  overshoot %.3f DDM%s  max |bank| %.2f°, |wx| %.1f°/s, |wx'| %.1f°/s²\n",
                    distance / 1000, air, a, overshoot, overshoot > 0.1 ? "  > 0.1" : "", max_bank / deg,
                    max_roll_rate / deg, max_roll_acceleration / deg);
        worst = std::max(worst, overshoot);
        over += overshoot > 0.1;
        if (distance == 15000.0) worst_15km = std::max(worst_15km, overshoot);
        EXPECT_LE(overshoot, 0.1) << distance << " " << air << " " << a;  // docs/specification.md §7
        if (which != "moderate turbulence") {  // whose gusts roll the aircraft themselves
          // 30° and the roll channel's overshoot as it leaves the saturated roll-in (0.64° at landing flaps)
          EXPECT_LE(max_bank, 31 * deg) << distance << " " << air << " " << a;
          EXPECT_LE(max_roll_rate, 6 * deg) << distance << " " << air << " " << a;
          EXPECT_LE(max_roll_acceleration, 3 * deg) << distance << " " << air << " " << a;
        }
      }
  std::printf("worst %.3f DDM (15 km: %.3f); %d of 40 captures beyond 0.1 DDM\n", worst, worst_15km, over);
}
