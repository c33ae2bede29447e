// docs/specification.md §13: the anthropocentric autoland's glideslope capture — the modelled pilot's §11 optimal
// capture with the identified criterion (sim::anthropocentric_capture, docs/pilot-landing.md) flown as a path by the
// autoland's Vy loop — against the conventional capture from the beam (deploy/scenarios/takeover_study.yaml: the same
// approach, calm air, both flown once without a takeover). With LANDSIM_GLIDESLOPE_CAPTURE_CSV set, both flights around
// the capture and the pilot's path go to that file (docs/tools/plot_glideslope_capture.py; `make docs-plots`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "landsim/core/units.hpp"
#include "landsim/nav/ils.hpp"
#include "landsim/sim/desired_trajectory.hpp"
#include "landsim/sim/runner.hpp"

using namespace landsim;

namespace {

constexpr double kWindow = 60.0;  // s after the capture start over which the captures are compared

struct CaptureFigures {
  double start_t = 0, start_x = 0;  // where the capture began
  double peak_ny_departure = 0;     // max |ny − ny at the start| over the window
  double elevator_travel = 0;       // ∫|dδB/dt| dt over the window, rad
  double peak_elevator_departure = 0;  // max |δB − δB at the start|, rad
  double overshoot = 0;             // m: the farthest beyond the glideslope once first within 0.5 m of it
  double join_x = 0, join_t = 0;    // from here on within 3 m of the glideslope (down to 150 m)
};

struct Flights {
  sim::Scenario scenario;
  sim::PilotCapture capture;
  std::map<std::string, std::vector<sim::Sample>> samples;  // by vehicle name
};

const Flights& flights() {
  static const Flights f = [] {
    Flights out;
    out.scenario = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/takeover_study.yaml");
    const sim::Vehicle& a = out.scenario.vehicles.at(0);
    out.capture = sim::anthropocentric_capture(out.scenario, a);
    sim::run_in_process(out.scenario, [&](const sim::Sample& x) {
      out.samples[out.scenario.vehicles.at(x.vehicle - 1).name].push_back(x);
    }, sim::desired_trajectory_solver(out.scenario));
    return out;
  }();
  return f;
}

double glideslope_offset(const sim::Sample& x, const nav::IlsGeometry& ils) {
  return x.x[kYg] - nav::glideslope_height(x.x[kXg], ils);
}

// The conventional capture begins when the beam comes down to the aircraft, the anthropocentric one at its path's
// start.
std::size_t capture_start(const std::vector<sim::Sample>& s, const nav::IlsGeometry& ils, std::optional<double> path_start) {
  for (std::size_t k = 0; k < s.size(); ++k)
    if (path_start ? s[k].x[kXg] >= *path_start : glideslope_offset(s[k], ils) >= 0.0) return k;
  return s.size();
}

CaptureFigures figures(const std::vector<sim::Sample>& s, const nav::IlsGeometry& ils, std::optional<double> path_start) {
  CaptureFigures f;
  const std::size_t k0 = capture_start(s, ils, path_start);
  if (k0 == s.size()) return f;
  f.start_t = s[k0].t;
  f.start_x = s[k0].x[kXg];
  std::size_t joined = s.size();
  std::optional<double> side;  // the side the glideslope was approached from: the offset's sign before reaching it
  for (std::size_t k = k0; k < s.size() && s[k].x[kYg] > 150.0; ++k) {
    const double off = glideslope_offset(s[k], ils);
    if (!side && std::abs(off) < 0.5) side = k == k0 ? -1.0 : std::copysign(1.0, glideslope_offset(s[k0], ils));
    if (side) f.overshoot = std::max(f.overshoot, -*side * off);
    if (std::abs(off) >= 3.0) joined = s.size();
    else if (joined == s.size()) joined = k;
    if (s[k].t - f.start_t > kWindow) continue;
    f.peak_ny_departure = std::max(f.peak_ny_departure, std::abs(s[k].normal_load_factor - s[k0].normal_load_factor));
    f.peak_elevator_departure = std::max(f.peak_elevator_departure, std::abs(s[k].u[kElevator] - s[k0].u[kElevator]));
    if (k > k0) f.elevator_travel += std::abs(s[k].u[kElevator] - s[k - 1].u[kElevator]);
  }
  if (joined < s.size()) {
    f.join_x = s[joined].x[kXg];
    f.join_t = s[joined].t;
  }
  return f;
}

void print(const char* name, const CaptureFigures& f) {
  std::printf("%-16s capture from X %.0f m (t %.1f s): joins the glideslope (±3 m) at X %.0f m, %.1f s / %.0f m later; "
              "max |Δny| %.4f, max |ΔδB| %.3f deg, elevator travel %.3f deg in %.0f s, overshoot %.2f m\n",
              name, f.start_x, f.start_t, f.join_x, f.join_t - f.start_t, f.join_x - f.start_x, f.peak_ny_departure,
              f.peak_elevator_departure / units::kDeg, f.elevator_travel / units::kDeg, kWindow, f.overshoot);
}

void write_csv(const Flights& f) {
  static const char* path = std::getenv("LANDSIM_GLIDESLOPE_CAPTURE_CSV");
  if (path == nullptr) return;
  std::ofstream out(path);
  out << "variant,t,x,h,h_glideslope,ny,elevator_deg\n";
  const nav::IlsGeometry& ils = f.scenario.vehicles.at(0).autoland->ils;
  const control::CapturePath& p = f.capture.path;
  for (std::size_t k = 0; k < p.x.size(); ++k)
    out << "pilot_path," << static_cast<double>(k) * 0.1 << ',' << p.x[k] << ',' << p.height[k] << ','
        << nav::glideslope_height(p.x[k], ils) << ",,\n";
  for (const auto& [name, samples] : f.samples)
    for (std::size_t k = 0; k < samples.size(); k += 10) {
      const sim::Sample& x = samples[k];
      if (x.x[kXg] < p.start() - 3000.0 || x.x[kXg] > p.end() + 3000.0) continue;
      out << name << ',' << x.t << ',' << x.x[kXg] << ',' << x.x[kYg] << ',' << nav::glideslope_height(x.x[kXg], ils)
          << ',' << x.normal_load_factor << ',' << x.u[kElevator] / units::kDeg << '\n';
    }
}

}  // namespace

TEST(AnthropocentricCapture, TheAutolandFliesThePilotsPathAndEndsOnTheGlideslope) {
  const Flights& f = flights();
  const control::CapturePath& p = f.capture.path;
  const nav::IlsGeometry& ils = f.scenario.vehicles.at(0).autoland->ils;
  std::printf("pilot's capture: lead %.1f m before the beam, %d §11 solutions, J %.5f, %zu iterations, "
              "offset at tf %.3f m, from X %.0f to %.0f m\n",
              f.capture.lead, f.capture.solves, f.capture.solution.evaluation.cost,
              f.capture.solution.history.size() - 1, f.capture.end_offset, p.start(), p.end());
  EXPECT_EQ(f.capture.solution.status, optim::GradientStatus::kConverged);
  EXPECT_LT(std::abs(f.capture.end_offset), 0.1);
  EXPECT_NEAR(p.height.front(), f.scenario.vehicles.at(0).autoland->altitude, 1e-6);

  const auto& s = f.samples.at("anthropocentric");
  double worst = 0;
  std::optional<double> end_t;
  for (const auto& x : s) {
    if (x.x[kXg] >= p.start() && x.x[kXg] <= p.end()) worst = std::max(worst, std::abs(x.x[kYg] - p.at(x.x[kXg]).height));
    if (!end_t && x.x[kXg] > p.end()) end_t = x.t;
  }
  ASSERT_TRUE(end_t.has_value());
  const auto later = std::find_if(s.begin(), s.end(), [&](const sim::Sample& x) { return x.t >= *end_t + 20.0; });
  ASSERT_NE(later, s.end());
  std::printf("flown within %.2f m of the pilot's path; 20 s after its end %.2f m off the glideslope\n", worst,
              glideslope_offset(*later, ils));
  EXPECT_LT(worst, 2.0);
  EXPECT_LT(std::abs(glideslope_offset(*later, ils)), 3.0);
  write_csv(f);
}

TEST(AnthropocentricCapture, IsGentlerThanTheConventionalCaptureFromTheBeam) {
  const Flights& f = flights();
  const nav::IlsGeometry& ils = f.scenario.vehicles.at(0).autoland->ils;
  const CaptureFigures a = figures(f.samples.at("anthropocentric"), ils, f.capture.path.start());
  const CaptureFigures c = figures(f.samples.at("conventional"), ils, std::nullopt);
  print("anthropocentric", a);
  print("conventional", c);
  EXPECT_LT(a.start_x, c.start_x);  // the pilot starts his capture before the beam reaches him
  // The pilot's push-over is gentle: a third of the conventional ny and elevator (measured 0.036 vs 0.146, 0.9° vs
  // 5.3°).
  EXPECT_LT(a.peak_ny_departure, 0.5 * c.peak_ny_departure);
  EXPECT_LT(a.peak_elevator_departure, 0.5 * c.peak_elevator_departure);
  EXPECT_LT(a.elevator_travel, c.elevator_travel);
  EXPECT_LT(a.overshoot, 0.5 * c.overshoot);  // no balloon above the beam (measured 0.0 m vs 10.6 m)
  EXPECT_LT(a.join_x, c.join_x);  // and on the glideslope (±3 m) earlier along the approach
}
