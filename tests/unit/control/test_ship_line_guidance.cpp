// docs/specification.md §14 (last item), [S] Fig. 7: the nonlinear B747 (approach_flaps20, 80 m/s, level at 300 m by
// the holds, turns coordinated, the [R] roll channel within the docs/specification.md §7 limits) flies the minimum-time
// bank program of libs/guidance onto the final-approach line of a moving ship (control/ship_line_guidance), re-planned
// every second, the final turn flown closed loop and its roll-out handed over to the linear line-tracking law. The
// initial states are the six of [S] Table 2 (z0, ψ0 normalised by (5) at our V) under the seed's ship and wind, and two
// in calm air behind a faster ship. With LANDSIM_SHIP_GUIDANCE_CSV set, the flown and the predicted tracks go to that
// file (docs/tools/plot_ship_guidance.py).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "control/designed_flight.hpp"
#include "landsim/control/ship_line_guidance.hpp"
#include "landsim/core/units.hpp"
#include "landsim/guidance/program_simulation.hpp"

using namespace landsim;

namespace {
constexpr double kDeg = units::kDeg;
constexpr double kAirspeed = 80, kHeight = 300;
constexpr double kBankLimit = 30 * kDeg;                    // γ0: docs/specification.md §7 above 100 m (the seed: 35°)
constexpr double kLateralTolerance = 15, kHeadingTolerance = 2 * kDeg;  // "on the line"
constexpr double kHold = 90;                                // s flown after the analytic end
// The flown time (until |Z| < 15 m and |Δψ| < 2° for good) against the analytic minimum at γ0: the roll channel
// needs 7 s to roll in and 12 s to reverse, the program is planned 5° inside γ0, and the linear law settles the last
// tens of metres slowly (docs/guidance.md, "Flown on the nonlinear aircraft"). Measured worst: 1.79 (1.85 before
// issue 17's turn coordination).
constexpr double kMaxTimeRatio = 2.0;

// The world of one flight, in the seed's terms: azimuths from north clockwise, deg; Xg north, Zg east.
struct World {
  double ship_speed = 10.3, ship_course = 22.5, ship_drift = 10, line_bearing = 45;  // [S] §3
  double wind_speed = 10, wind_direction = 135;  // navigational: where it blows to
};
const World kSeedWorld{};
const World kCalmWorld{15, 300, 0, -20, 0, 0};

struct Case {
  std::string name;
  double z0;        // [S] (5) at V = 80 m/s
  double psi0_deg;  // air heading relative to the line, right positive
  World world;
  double along0 = -6000;  // m, on the line before the touchdown point
};

struct Result {
  std::string structure;       // of the analytic program at γ0 from the initial state
  double analytic_time = 0;    // its τ_m V/g, s
  double flown_time = 0;       // s, from the start until |Z| and |Δψ| stay inside the tolerances
  double handover_time = 0;    // s
  double final_lateral = 0;    // m, at the end (analytic + kHold)
  double final_heading = 0;    // rad, air heading minus ψ_П at the end
  double worst_lateral_after = 0;  // m, largest |Z| after the flown time
  RollExtremes roll;
};

Eigen::Vector2d horizontal(const Eigen::Vector3d& v) { return {v.x(), v.z()}; }

ship::ShipParameters ship_of(const World& w) {
  ship::ShipParameters p;  // ψ of docs/specification.md §0 is positive to the left: the negative of an azimuth
  p.course = -w.ship_course * kDeg;
  p.drift = -w.ship_drift * kDeg;
  p.speed = w.ship_speed;
  p.approach_bearing = -w.line_bearing * kDeg;
  return p;
}

Eigen::Vector3d wind_of(const World& w) {
  return {w.wind_speed * std::cos(w.wind_direction * kDeg), 0, w.wind_speed * std::sin(w.wind_direction * kDeg)};
}

// One CSV row: the case, the source (flown / program), t, the aircraft and the touchdown point on the ground, the
// aircraft on the line's axes, the bank.
void write_row(std::ofstream& out, const std::string& name, const char* source, double t, const Eigen::Vector2d& ac,
               const Eigen::Vector2d& ship, double along, double lateral, double bank) {
  out << name << ',' << source << ',' << t << ',' << ac.x() << ',' << ac.y() << ',' << ship.x() << ',' << ship.y()
      << ',' << along << ',' << lateral << ',' << bank / kDeg << '\n';
}

std::ofstream* csv() {
  static const char* path = std::getenv("LANDSIM_SHIP_GUIDANCE_CSV");
  static std::ofstream out;
  if (path == nullptr) return nullptr;
  if (!out.is_open()) out.open(path), out << "case,source,t,x,z,ship_x,ship_z,along,lateral,bank_deg\n";
  return &out;
}

// The analytic program's predicted track (the kinematic model (4) under it), back on the ground.
void write_program(const Case& c, const guidance::GuidanceProblem& problem, const guidance::BankProgram& program,
                   const ship::ShipParameters& sp) {
  std::ofstream* out = csv();
  if (out == nullptr) return;
  const auto n = guidance::normalisation(problem);
  for (const auto& s : guidance::simulate_program(guidance::normalise(problem), program, 0.01, 30 / n.time_scale())) {
    const double t = s.tau * n.time_scale();
    const ship::ShipState ship = ship::ship_state(sp, t);
    const double psi = ship.approach_heading;
    const Eigen::Vector2d along(std::cos(psi), -std::sin(psi)), right(std::sin(psi), std::cos(psi));
    const double x = s.state.x * n.length_scale(), z = s.state.z * n.length_scale();
    const Eigen::Vector2d p = horizontal(ship.touchdown_point) + x * along + z * right;
    write_row(*out, c.name, "program", t, p, horizontal(ship.touchdown_point), x, z, s.bank_sign * kBankLimit);
  }
}

Result fly(const Case& c) {
  const ship::ShipParameters sp = ship_of(c.world);
  const Eigen::Vector3d wind = wind_of(c.world);
  const Eigen::Vector2d wind_h = horizontal(wind);
  const ship::ShipState ship0 = ship::ship_state(sp, 0);
  const double psi_line = ship0.approach_heading;
  const Eigen::Vector2d along(std::cos(psi_line), -std::sin(psi_line)), right(std::sin(psi_line), std::cos(psi_line));
  const Eigen::Vector2d start = c.along0 * along + c.z0 * kAirspeed * kAirspeed / kGravity * right;

  airframe::TrimRequest req;
  req.airspeed = kAirspeed;
  req.height = kHeight;
  req.heading = psi_line - c.psi0_deg * kDeg;  // relative heading positive right = ψ smaller
  req.x = start.x();
  req.z = start.y();
  req.environment.wind = wind;
  DesignedFlight flight("approach_flaps20", req);
  BankFlight autopilot(flight, kHeight, kAirspeed);
  control::ShipLineGuidanceParams gp;
  gp.bank_limit = kBankLimit;
  control::ShipLineGuidance guidance(gp);

  State x = flight.trim.x;
  Controls u = flight.trim.u;
  Result r;
  const double frame = DesignedFlight::kFrame;
  double end = 1e9, last_outside = 0;
  std::vector<double> lateral_track;
  for (int k = 0; k * frame <= end; ++k) {
    const double t = k * frame;
    const ship::ShipState ship = ship::ship_state(sp, t);
    const auto e = flight.evaluate(x, u);
    const control::HorizontalMotion m{{x[kXg], x[kZg]}, {e.xdot[kXg], e.xdot[kZg]}};
    const double bank_cmd = guidance.bank_command(t, m, ship, wind_h);
    if (k == 0) {  // the analytic minimum at the aircraft's bank limit γ0, from the initial state
      const auto problem = control::ship_line_problem(control::relative_to_line(m, ship, wind_h), kBankLimit);
      const auto program = guidance::min_time_program(problem);
      r.structure = program.structure();
      r.analytic_time = program.total_time * guidance::normalisation(problem).time_scale();
      end = r.analytic_time + kHold;
      write_program(c, problem, program, sp);
    }
    const control::LineRelativeState rel = control::relative_to_line(m, ship, wind_h);
    const double heading_error = guidance::wrapped_heading(rel.heading - rel.line_heading);
    if (std::abs(rel.lateral) >= kLateralTolerance || std::abs(heading_error) >= kHeadingTolerance) last_outside = t;
    lateral_track.push_back(rel.lateral);
    r.final_lateral = rel.lateral;
    r.final_heading = heading_error;
    if (std::ofstream* out = csv(); out != nullptr && k % 50 == 0)
      write_row(*out, c.name, "flown", t, m.position, horizontal(ship.touchdown_point), rel.along, rel.lateral,
                x[kGamma]);
    r.roll.add(x);
    u = autopilot.controls(x, e, bank_cmd);
    x = flight.plant.step(x, u, wind, t).x;
  }
  r.flown_time = last_outside + frame;
  r.handover_time = guidance.handover_time().value_or(-1);
  for (std::size_t k = static_cast<std::size_t>(r.flown_time / frame); k < lateral_track.size(); ++k)
    r.worst_lateral_after = std::max(r.worst_lateral_after, std::abs(lateral_track[k]));
  return r;
}

std::vector<Case> every_case() {
  return {{"S1", -1, 100, kSeedWorld},   {"S2", 1, 100, kSeedWorld},    {"S3", 3.5, -150, kSeedWorld},
          {"S4", 0, -150, kSeedWorld},   {"S5", -3, -150, kSeedWorld},  {"S6", -5, 150, kSeedWorld},
          {"C1", 4, -60, kCalmWorld, -8000}, {"C2", -2, 30, kCalmWorld, -8000}};
}
}  // namespace

TEST(ShipLineGuidance, NonlinearAircraftFliesTheMinimumTimeProgramOntoTheMovingLine) {
  std::printf("case  z0     ψ0     program       analytic s  flown s  excess  hand-over s  |Z| end m  Δψ end °  "
              "|Z| after m  |γ|max °  |ωx|max °/s\n");
  double worst_ratio = 0;
  for (const Case& c : every_case()) {
    const Result r = fly(c);
    const double excess = r.flown_time / r.analytic_time - 1;
    std::printf("%-4s %5.1f %6.0f   %-12s %8.1f %9.1f %6.1f%% %10.1f %10.2f %9.3f %11.2f %9.1f %10.2f\n",
                c.name.c_str(), c.z0, c.psi0_deg, r.structure.c_str(), r.analytic_time, r.flown_time, 100 * excess,
                r.handover_time, std::abs(r.final_lateral), r.final_heading / kDeg, r.worst_lateral_after,
                r.roll.max_bank / kDeg, r.roll.max_roll_rate / kDeg);
    EXPECT_LT(std::abs(r.final_lateral), kLateralTolerance) << c.name;
    EXPECT_LT(std::abs(r.final_heading), kHeadingTolerance) << c.name;
    EXPECT_LT(r.flown_time, kMaxTimeRatio * r.analytic_time) << c.name;
    EXPECT_GT(r.flown_time, r.analytic_time) << c.name;  // nothing beats the minimum time
    worst_ratio = std::max(worst_ratio, r.flown_time / r.analytic_time);
    EXPECT_LE(r.roll.max_bank, kBankLimit * 1.02) << c.name;
    EXPECT_LE(r.roll.max_roll_rate, 6 * kDeg * 1.05) << c.name;
  }
  std::printf("worst flown / analytic time: %.2f\n", worst_ratio);
}

// The bank-change lead's roll_lag (docs/guidance.md): on this B747 (flaps 20, 80 m/s, 300 m; the bank flight of the
// runs above) the bank passes the mid-point of a 0 → 30° change and of a +30° → −30° reversal this long after the
// command, beyond the half-transition of the reference the lead assumes (6°/s, 3°/s²). roll_lag is the larger of the
// two lags, rounded up.
TEST(ShipLineGuidance, TheRollLagIsTheBanksDelayPastTheMidPointBehindItsReference) {
  airframe::TrimRequest req;
  req.airspeed = kAirspeed;
  req.height = kHeight;
  DesignedFlight flight("approach_flaps20", req);
  BankFlight autopilot(flight, kHeight, kAirspeed);
  State x = flight.trim.x;
  Controls u = flight.trim.u;
  double roll_in = -1, reversal = -1;  // s after the command, the bank at the change's mid-point
  const double frame = DesignedFlight::kFrame;
  for (int k = 0; k * frame <= 80; ++k) {
    const double t = k * frame;
    const double command = t < 1 ? 0.0 : t < 41 ? kBankLimit : -kBankLimit;
    const auto e = flight.evaluate(x, u);
    u = autopilot.controls(x, e, command);
    x = flight.plant.step(x, u, Eigen::Vector3d::Zero(), t).x;
    if (roll_in < 0 && x[kGamma] >= 0.5 * kBankLimit) roll_in = t + frame - 1;
    if (t > 41 && reversal < 0 && x[kGamma] <= 0) reversal = t + frame - 41;
  }
  const control::ShipLineGuidanceParams p;
  const double lag_in = roll_in - (control::bank_change_lead(kBankLimit, p) - p.roll_lag);
  const double lag_reversal = reversal - (control::bank_change_lead(2 * kBankLimit, p) - p.roll_lag);
  std::printf("mid-point after %.2f s (0 -> 30 deg) and %.2f s (reversal): lags %.2f s and %.2f s behind the "
              "reference, roll_lag %.1f s\n", roll_in, reversal, lag_in, lag_reversal, p.roll_lag);
  ASSERT_GT(roll_in, 0);
  ASSERT_GT(reversal, 0);
  EXPECT_LE(std::max(lag_in, lag_reversal), p.roll_lag);
  EXPECT_GT(std::max(lag_in, lag_reversal), p.roll_lag - 0.5);
}
