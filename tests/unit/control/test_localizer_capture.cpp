// docs/specification.md §7, [Z]: localizer capture flown on the nonlinear B747 — vectoring at 30…115° from 10 and 15
// km, turn start from Zзад, capture law through the roll channel — calm and with a 10 m/s crosswind, with and without
// the crosswind lead Zупр; and the εk-only start of [Z]. With LANDSIM_CAPTURES_CSV set, every flight's track is
// appended to that file (docs/tools/plot_captures.py draws the top view; `make docs-plots`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "landsim/core/units.hpp"
#include "control/designed_flight.hpp"
#include "landsim/control/lateral_guidance.hpp"
#include "landsim/control/localizer_turn.hpp"

using namespace landsim;

namespace {
constexpr double kDeg = landsim::units::kDeg;

struct Capture : RollExtremes {
  double overshoot_ddm = 0;  // the largest DDM beyond the course after first crossing it
  double ddm_at_glideslope = 0;  // |DDM| when the aircraft reaches the glideslope's intercept
  bool turned = false;
};

struct Flight {
  double intercept_deg;
  double crosswind = 0;       // m/s along +Z
  double distance = 15000;    // m before the aim point where the vectoring starts
  double height = 450;        // m, level (300 m from 10 km: the glideslope is met 5.7 km out)
  bool linear_zone_only = false;
  bool crosswind_lead = true;
};

// The track, one row a second, for the top-view plot.
void append_track(const Flight& f, double t, const State& x, double ddm) {
  static const char* path = std::getenv("LANDSIM_CAPTURES_CSV");
  if (path == nullptr) return;
  std::ofstream out(path, std::ios::app);
  if (out.tellp() == 0) out << "intercept_deg,crosswind,distance,start,lead,t,x,z,bank_deg,ddm\n";
  out << f.intercept_deg << ',' << f.crosswind << ',' << f.distance << ','
      << (f.linear_zone_only ? "ek_only" : "z_turn") << ',' << f.crosswind_lead << ',' << t << ',' << x[kXg] << ','
      << x[kZg] << ',' << x[kGamma] / kDeg << ',' << ddm << '\n';
}

Capture fly(const Flight& f) {
  const double intercept_deg = f.intercept_deg, crosswind = f.crosswind;
  const bool linear_zone_only = f.linear_zone_only;
  const double v = 80, h = f.height;
  const Eigen::Vector3d wind(0, 0, crosswind);
  const double psi0 = -intercept_deg * kDeg;  // nose right of the course: towards +Z
  const double z_turn = control::turn_start_offset(v, psi0).total();
  airframe::TrimRequest req;
  req.airspeed = v;
  req.height = h;
  req.heading = psi0;
  req.x = -f.distance;
  req.z = -(z_turn + 20 * v * std::sin(intercept_deg * kDeg));  // 20 s of vectoring before the turn
  req.environment.wind = wind;
  DesignedFlight flight("approach_flaps20", req);
  const auto& trim = flight.trim;
  const double frame = DesignedFlight::kFrame;
  BankFlight autopilot(flight, h, v);
  const nav::IlsGeometry ils;
  control::LateralGuidanceParams lp;
  lp.vectoring_heading = psi0;
  lp.start_on_linear_zone = linear_zone_only;
  lp.crosswind_lead = f.crosswind_lead;
  control::LateralGuidance guidance(lp, ils);
  State x = trim.x;
  Controls u = trim.u;
  Capture c;
  const double x_glideslope = -h / std::tan(3 * kDeg);
  bool crossed = false, at_gs = false;
  for (int k = 0; k * frame < 400 && x[kXg] < -3000; ++k) {  // to 3 km before the aim point
    const double time = k * frame;
    const auto e = flight.evaluate(x, u);
    const auto dev = nav::ils_deviation({x[kXg], x[kYg], x[kZg]}, ils);
    const double gs = std::hypot(e.xdot[kXg], e.xdot[kZg]);
    const double bank_cmd =
        guidance.bank_command({time, x[kPsi], x[kZg], e.xdot[kZg], e.xdot[kXg], gs, e.airspeed, dev});
    if (k % 100 == 0) append_track(f, time, x, dev.localizer_ddm);
    u = autopilot.controls(x, e, bank_cmd);
    crossed = crossed || x[kZg] > 0;
    if (crossed) c.overshoot_ddm = std::max(c.overshoot_ddm, dev.localizer_ddm);
    if (!at_gs && x[kXg] >= x_glideslope) at_gs = true, c.ddm_at_glideslope = std::abs(dev.localizer_ddm);
    c.add(x);
    x = flight.plant.step(x, u, wind, time).x;
  }
  c.turned = guidance.turn_start().has_value();
  std::printf("%2.0f km  Δφ %5.1f°  wind %5.1f%s  %-7s overshoot %.3f DDM  |γ| %.1f°  |ωx| %.2f°/s  |ω̇x| %.2f°/s²  "
              "DDM at the glideslope %.4f\n", f.distance / 1000, intercept_deg, crosswind, f.crosswind_lead ? "" : " no lead",
              linear_zone_only ? "εk-only" : "Zзад",
              c.overshoot_ddm, c.max_bank / kDeg, c.max_roll_rate / kDeg, c.max_roll_acc / kDeg, c.ddm_at_glideslope);
  return c;
}

// Every intercept angle, from 15 km at 450 m and from 10 km at 300 m, calm and in a 10 m/s crosswind either way.
std::vector<Flight> every_capture(bool crosswind_lead) {
  std::vector<Flight> flights;
  for (const auto& [distance, height] : {std::pair{15000.0, 450.0}, std::pair{10000.0, 300.0}})
    for (double crosswind : {0.0, 10.0, -10.0})
      for (double a : {30.0, 45.0, 60.0, 90.0, 115.0}) {
        Flight f{a, crosswind, distance, height};
        f.crosswind_lead = crosswind_lead;
        flights.push_back(f);
      }
  return flights;
}
}  // namespace

TEST(LocalizerCapture, FromZWithinTheLimitsAtEveryInterceptAngle) {
  for (const Flight& f : every_capture(true)) {
    const Capture c = fly(f);
    ASSERT_TRUE(c.turned);
    if (f.crosswind == 0.0) {
      EXPECT_LE(c.overshoot_ddm, 0.1) << f.intercept_deg;  // docs/specification.md §7, calm air
    }
    EXPECT_LE(c.max_bank, 30 * kDeg * 1.02) << f.intercept_deg;
    EXPECT_LE(c.max_roll_rate, 6 * kDeg * 1.05) << f.intercept_deg;
    EXPECT_LE(c.max_roll_acc, 3 * kDeg * 1.5) << f.intercept_deg;
    EXPECT_LT(c.ddm_at_glideslope, 0.02) << f.intercept_deg;  // the transient is over before the glideslope capture
  }
}

TEST(LocalizerCapture, CrosswindLeadReducesTheCrosswindOvershoot) {
  double worst_with = 0, worst_without = 0;
  for (const Flight& f : every_capture(false)) {
    if (f.crosswind == 0.0) continue;
    Flight led = f;
    led.crosswind_lead = true;
    worst_without = std::max(worst_without, fly(f).overshoot_ddm);
    worst_with = std::max(worst_with, fly(led).overshoot_ddm);
  }
  std::printf("worst crosswind overshoot: %.3f DDM without Zупр, %.3f DDM with it\n", worst_without, worst_with);
  EXPECT_LT(worst_with, worst_without);
}

TEST(LocalizerCapture, StartingOnTheLinearZoneOnlyOvershootsMore) {
  for (double a : {60.0, 90.0}) {
    Flight z{a}, ek{a};
    ek.linear_zone_only = true;
    EXPECT_GT(fly(ek).overshoot_ddm, fly(z).overshoot_ddm) << a;
  }
}
