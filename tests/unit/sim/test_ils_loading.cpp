// The scenario's `ils:` and `loading:` (docs/scenario-file.md "ILS", "Loading"): parsed with units, refused outside
// ICAO's tolerances and the aircraft's loading limits naming file, line and field, and flown: a misaligned localizer
// moves the autoland's touchdown sideways by range × offset, a biased glide path puts the approach off the true one,
// a heavier aircraft trims at a higher angle of attack, an aft CG at a more trailing-edge-down elevator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "landsim/core/units.hpp"
#include "landsim/nav/ils.hpp"
#include "landsim/sim/input_error.hpp"
#include "landsim/sim/runner.hpp"
#include "landsim/sim/scenario.hpp"
#include "sim/temp_files.hpp"

using namespace landsim;

namespace {

// A shipped scenario with its aircraft path made absolute and `extra` appended (top-level keys).
std::string scenario_with(const std::string& name, const std::string& extra) {
  return edited(source_file("deploy/scenarios/" + name), "aircraft: ../aircraft/b747-100.yaml",
                "aircraft: " + std::string(LANDSIM_SOURCE_DIR) + "/deploy/aircraft/b747-100.yaml") +
         extra;
}

sim::Scenario load(const std::string& text) { return sim::load_scenario(write_temp("scenario.yaml", text)); }

void expect_refused(const std::string& extra, const std::string& field, const std::string& says) {
  const std::string text = scenario_with("autoland.yaml", extra);
  try {
    load(text);
    FAIL() << "accepted: " << field;
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(e.line(), line_of(text, field.substr(field.rfind('.') + 1) + ":")) << e.what();
    EXPECT_NE(std::string(e.what()).find("scenario.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

const sim::Sample& touchdown(const sim::Scenario& s) {
  static sim::VehicleResult r;  // the last run's
  r = sim::run_in_process(s, [](const sim::Sample&) {}).vehicles.front();
  EXPECT_EQ(r.reason, sim::EndReason::kTouchdown) << r.message;
  return r.last;
}

}  // namespace

TEST(ScenarioIls, ParsesWithUnitsAndReachesEveryAutolandAndPilot) {
  const auto s = load(scenario_with("pilot_landing.yaml",
                                    "ils:\n  glideslope_angle: 3.2 deg\n  localizer_offset: 0.1 deg\n"
                                    "  glideslope_offset: -0.003 rad\n  localizer_antenna_x: 3500 m\n"));
  EXPECT_NEAR(s.ils.glideslope_angle, 3.2 * units::kDeg, 1e-15);
  EXPECT_NEAR(s.ils.localizer_offset, 0.1 * units::kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(s.ils.glideslope_offset, -0.003);
  EXPECT_DOUBLE_EQ(s.ils.localizer_x, 3500.0);
  EXPECT_NEAR(s.ils.glideslope_linear_zone, 0.12 * 3.2 * units::kDeg, 1e-15);  // Annex 10 3.1.5.6: 0.12 θ
  const auto& v = s.vehicles.front();
  ASSERT_TRUE(v.pilot);
  EXPECT_EQ(v.pilot->ils.localizer_offset, s.ils.localizer_offset);
  EXPECT_EQ(v.pilot->ils.glideslope_angle, s.ils.glideslope_angle);
  const auto a = load(scenario_with("autoland.yaml", "ils: {glideslope_offset: 0.1 deg}\n"));
  EXPECT_EQ(a.vehicles.front().autoland->ils.glideslope_offset, 0.1 * units::kDeg);
  EXPECT_EQ(a.vehicles.front().autoland->ils.glideslope_angle, nav::IlsGeometry{}.glideslope_angle);
}

TEST(ScenarioLoading, ReplacesTheAircraftsMassAndCg) {
  const auto base = load(scenario_with("default.yaml", ""));
  const auto s = load(scenario_with("default.yaml", "loading: {mass: 480000 lb, cg: 30}\n"));
  EXPECT_NEAR(s.aircraft.mass, 480000 * 0.45359237, 1e-6);
  EXPECT_EQ(s.aircraft.cg, 30.0);
  const double scale = s.aircraft.mass / base.aircraft.mass;  // the radii of gyration kept
  EXPECT_NEAR(s.aircraft.iz, base.aircraft.iz * scale, 1e-6 * base.aircraft.iz);
  EXPECT_NEAR(s.aircraft.ixy, base.aircraft.ixy * scale, 1e-6 * std::abs(base.aircraft.ixy));
  // The gear stays on the structure: 5 % MAC aft of the CG's old place, it is that much further forward of the CG.
  EXPECT_NEAR(s.aircraft.main_gear.x() - base.aircraft.main_gear.x(), 0.05 * base.aircraft.chord, 1e-12);
}

// ICAO's tolerances for the beams, the aircraft file's validity for the loading (docs/scenario-file.md).
TEST(ScenarioIlsAndLoading, OutsideTheirLimitsAreRefused) {
  const struct {
    const char *extra, *field, *says;
  } cases[] = {
      {"ils: {glideslope_angle: 4.5 deg}\n", "ils.glideslope_angle", "2.5…3.5 deg"},
      {"ils:\n  glideslope_offset: 0.3 deg\n", "ils.glideslope_offset", "3.1.5.1.2.2"},
      {"ils:\n  localizer_offset: -0.2 deg\n", "ils.localizer_offset", "±10.5 m at the threshold"},
      {"ils:\n  localizer_antenna_x: -100 m\n", "ils.localizer_antenna_x", "beyond the glideslope antenna"},
      {"ils:\n  colour: blue\n", "ils.colour", "unknown key"},
      {"loading:\n  mass: 600000 lb\n", "loading.mass", "mass_min, mass_max"},
      {"loading:\n  mass: 300 m\n", "loading.mass", "a mass"},
      {"loading:\n  cg: 40\n", "loading.cg", "cg_min, cg_max"},
  };
  for (const auto& c : cases) expect_refused(c.extra, c.field, c.says);
}

// The trims use the loaded aircraft: the same speed and path, more lift needed, a higher α (θ − γ on the path).
TEST(ScenarioLoading, AHeavierAircraftTrimsAtAHigherAngleOfAttack) {
  const auto light = load(scenario_with("default.yaml", "loading: {mass: 400000 lb}\n"));
  const auto heavy = load(scenario_with("default.yaml", "loading: {mass: 560000 lb}\n"));
  const double pitch_light = light.vehicles.front().initial_state[kTheta];
  const double pitch_heavy = heavy.vehicles.front().initial_state[kTheta];
  std::printf("pitch on the -3 deg path at 140 kt: %.3f deg at 400000 lb, %.3f deg at 560000 lb\n",
              pitch_light / units::kDeg, pitch_heavy / units::kDeg);
  EXPECT_GT(pitch_heavy - pitch_light, 1.0 * units::kDeg);  // Cy ∝ m: Δα ≈ (1 − 400/560)·Cy/Cy^α
}

// docs/specification.md §1: mz carries Cy·(x̄T − 25)·0.01, nose-up for an aft CG; the elevator (mz^δB < 0) trims it
// trailing edge down.
TEST(ScenarioLoading, AnAftCgTrimsAtAMoreTrailingEdgeDownElevator) {
  const auto fwd = load(scenario_with("default.yaml", "loading: {cg: 18}\n"));
  const auto aft = load(scenario_with("default.yaml", "loading: {cg: 32}\n"));
  const double d_fwd = fwd.vehicles.front().initial_controls[kElevator];
  const double d_aft = aft.vehicles.front().initial_controls[kElevator];
  std::printf("trim elevator: %.3f deg at 18 %% MAC, %.3f deg at 32 %% MAC\n", d_fwd / units::kDeg, d_aft / units::kDeg);
  EXPECT_GT(d_aft - d_fwd, 1.0 * units::kDeg);
}

// The localizer course turned by b about its antenna: the autoland lands on it, (x_loc − X_td)·tan b to the right.
TEST(ScenarioIls, ALocalizerOffsetMovesTheTouchdownSidewaysByRangeTimesOffset) {
  const double b = 0.15 * units::kDeg;
  const sim::Sample plain = touchdown(load(scenario_with("autoland.yaml", "")));
  const sim::Sample biased = touchdown(load(scenario_with("autoland.yaml", "ils: {localizer_offset: 0.15 deg}\n")));
  const double expected = (nav::IlsGeometry{}.localizer_x - biased.x[kXg]) * std::tan(b);
  std::printf("touchdown Z: %.2f m unbiased, %.2f m with a 0.15 deg course (range x offset: %.2f m)\n", plain.x[kZg],
              biased.x[kZg], expected);
  EXPECT_NEAR(biased.x[kZg] - plain.x[kZg], expected, 0.15 * expected);
}

// Issue 16: every frame records its deviations in DDM from the ILS as received — libs/nav's at the recorded centre of
// mass, through a biased beam too — and a deck landing none (NaN: its ILS moves with the deck).
TEST(ScenarioIls, EveryFrameRecordsTheReceivedDeviationsInDdm) {
  const sim::Scenario s = load(scenario_with("autoland.yaml", "ils: {localizer_offset: 0.1 deg, glideslope_offset: 0.1 deg}\n"));
  std::size_t frames = 0, saturated = 0;
  sim::run_in_process(s, [&](const sim::Sample& x) {
    const nav::IlsDeviation d = nav::ils_deviation(x.x.segment<3>(kXg), s.ils);
    ASSERT_EQ(x.localizer_ddm, d.localizer_ddm) << x.t;
    ASSERT_EQ(x.glideslope_ddm, d.glideslope_ddm) << x.t;
    saturated += std::abs(x.localizer_ddm) == s.ils.localizer_ddm_at_zone;
    ++frames;
  });
  EXPECT_GT(frames, 1000u);
  EXPECT_GT(saturated, 0u);  // the vectoring starts outside the localizer's linear zone
  const sim::Scenario deck = sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/ship_landing.yaml");
  sim::Scenario one = deck;
  one.end_time = 1.0;
  bool checked = false;
  sim::run_in_process(one, [&](const sim::Sample& x) {
    if (!one.vehicle(x.vehicle).lands_on_deck()) return;
    EXPECT_TRUE(std::isnan(x.localizer_ddm) && std::isnan(x.glideslope_ddm));
    checked = true;
  }, sim::DesiredTrajectorySolver{[](const sim::Vehicle&) { return control::DesiredTrajectory{}; }});
  EXPECT_TRUE(checked);
}

// Issue 17: the autoland's height integral is the scenario's choice (off unless asked), and a pilot's §11 regulator.
TEST(ScenarioAutoland, TheHeightIntegralAndThePilotsRegulatorAreChosenInTheScenario) {
  const sim::Scenario plain = load(scenario_with("takeover.yaml", ""));
  EXPECT_FALSE(plain.vehicles.at(0).autoland->height_integral);
  EXPECT_FALSE(plain.vehicles.at(0).pilot->capture_regulator);
  std::string text = scenario_with("takeover.yaml", "");
  text = edited(text, "desired_trajectory: anthropocentric}", "desired_trajectory: anthropocentric, height_integral: true}");
  text = edited(text, "  airspeed: 140 kt\ntakeover", "  airspeed: 140 kt\n  capture: regulator\ntakeover");
  const sim::Scenario chosen = load(text);
  EXPECT_TRUE(chosen.vehicles.at(0).autoland->height_integral);
  EXPECT_TRUE(chosen.vehicles.at(0).pilot->capture_regulator);
  try {
    load(edited(text, "capture: regulator", "capture: optimal"));
    FAIL() << "accepted capture: optimal";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.field(), "pilot.capture") << e.what();  // a one-vehicle scenario's top-level pilot
  }
  // Not on a deck: the §11 capture is a runway glideslope's.
  const std::string deck = edited(scenario_with("ship_landing.yaml", ""), "      airspeed: 140 kt\n  - name: anthropocentric, takeover",
                                  "      airspeed: 140 kt\n      capture: regulator\n  - name: anthropocentric, takeover");
  try {
    load(deck);
    FAIL() << "accepted capture: regulator on a deck landing";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a deck landing"), std::string::npos) << e.what();
  }
}

// A glide path steeper as received flies above the true one: the monitor, measuring from the true path, sees it
// (≈ range × bias at 300 m), and the aircraft reaches the flare height nearer the antenna.
TEST(ScenarioIls, AGlidePathBiasShowsAgainstTheTruePathAndMovesTheTouchdown) {
  const auto fly = [](const std::string& extra) {
    const auto s = load(scenario_with("autoland.yaml", extra));
    return sim::run_in_process(s, [](const sim::Sample&) {}).vehicles.front();
  };
  const sim::VehicleResult plain = fly(""), steep = fly("ils: {glideslope_offset: 0.2 deg}\n"),
                           shallow = fly("ils: {glideslope_offset: -0.2 deg}\n");
  for (const auto* r : {&plain, &steep, &shallow}) ASSERT_EQ(r->reason, sim::EndReason::kTouchdown) << r->message;
  std::printf("touchdown X: %.1f m unbiased, %.1f m steeper by 0.2 deg, %.1f m shallower; max deviation from the true "
              "path %.2f / %.2f / %.2f m\n",
              plain.last.x[kXg], steep.last.x[kXg], shallow.last.x[kXg], plain.approach.max_glideslope_deviation,
              steep.approach.max_glideslope_deviation, shallow.approach.max_glideslope_deviation);
  // At 300 m the true path is 300 / tan 3° ≈ 5700 m out: a 0.2° bias is ≈ 20 m above or below it.
  const double at_300m = 300.0 / std::tan(3.0 * units::kDeg) * std::tan(0.2 * units::kDeg);
  EXPECT_NEAR(steep.approach.max_glideslope_deviation, at_300m, 0.25 * at_300m);
  EXPECT_NEAR(shallow.approach.max_glideslope_deviation, at_300m, 0.25 * at_300m);
  EXPECT_LT(plain.approach.max_glideslope_deviation, 0.25 * at_300m);
  EXPECT_GT(steep.last.x[kXg], plain.last.x[kXg]);
  EXPECT_LT(shallow.last.x[kXg], plain.last.x[kXg]);
}
