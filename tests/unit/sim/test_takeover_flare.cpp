// Issue 17, docs/specification.md §10, §13: why the pilot who takes over at his flare height in make demo's world
// (light Dryden turbulence, 10 kt across the runway) lands outside the tolerances so often — the reason is the flare
// law of [A] §3 itself, not the parameters chosen for it. Over the laws that keep the speed (R2, R4), the seed's range
// of K_y and of the lead T1 and lag T_D, flown from the zone's centre (the calm-air H_opt of each), no flare lands
// within in as many draws of the turbulence as the conventional autoland's flare does (docs/pilot-landing.md "A
// takeover in the weather").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "landsim/sim/flare_trial.hpp"
#include "landsim/sim/scenario_overrides.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

using namespace landsim;

namespace {

constexpr int kDraws = 10;
const std::string kDemo = std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/demo.yaml";

// The demo's conventional autoland — alone, its turbulence drawn from `seed` — with or without its pilot taking
// over at his flare height.
sim::Scenario conventional(int seed, bool takeover) {
  sim::Scenario s = sim::load_scenario(kDemo, {{"atmosphere.turbulence.seed", std::to_string(seed), "test"}});
  const sim::Vehicle v = s.vehicles.at(takeover ? 3 : 2);
  s.vehicles = {v};
  return s;
}

bool lands_within(const sim::Scenario& s) {
  const sim::VehicleResult r = sim::run_in_process(s, [](const sim::Sample&) {}).vehicles.front();
  return r.reason == sim::EndReason::kTouchdown && sim::evaluate_touchdown(r.landing, s.tolerances).within_tolerances();
}

}  // namespace

TEST(TakeoverFlare, NoFlareOfThePilotTakingOverInLightTurbulenceLandsWithinAsOftenAsTheAutoland) {
  int autoland = 0;
  for (int k = 0; k < kDraws; ++k) autoland += lands_within(conventional(1000 + k, false));
  std::printf("the conventional autoland (15 m, R2's exponential flare): within %d of %d\n", autoland, kDraws);
  EXPECT_GE(autoland, kDraws - 1);

  const sim::Scenario demo = sim::load_scenario(kDemo);
  int best = 0;
  struct Pilot { double td, t1; };
  for (const Pilot p : {Pilot{2.0, 0.2}, Pilot{2.0, 0.5}, Pilot{0.5, 0.5}})  // the seed's, and [A]'s range ends
    for (control::FlareThrust law : {control::FlareThrust::kR2, control::FlareThrust::kR4})
      for (double k_y_deg : {0.075, 0.13, 0.25}) {
        const double k_y = k_y_deg * units::kDeg;
        sim::FlareTrialSetup calm = sim::nominal_landing(demo, demo.vehicles.front(), sim::flare_zone_tolerances());
        calm.scenario.vehicles.front().pilot->flare.td = p.td;
        calm.scenario.vehicles.front().pilot->flare.t1 = p.t1;
        const pilot::FlareZone zone = pilot::find_flare_zone(sim::flare_trials(calm), law, k_y);
        ASSERT_FALSE(zone.empty());
        int within = 0;
        for (int k = 0; k < kDraws; ++k) {
          sim::Scenario s = conventional(1000 + k, true);
          pilot::PilotSettings& pilot = *s.vehicles.front().pilot;
          pilot.flare.td = p.td, pilot.flare.t1 = p.t1, pilot.flare.gain = k_y;
          pilot.flare_law.thrust = law, pilot.flare_law.height = zone.optimum();
          s.vehicles.front().takeover->gear_height = zone.optimum();
          within += lands_within(s);
        }
        std::printf("T_D %.1f s, T1 %.1f s, R%d, K_y %.3f deg/m, from %.1f m (zone %.1f … %.1f m): within %d of %d\n",
                    p.td, p.t1, static_cast<int>(law) + 1, k_y_deg, zone.optimum(), zone.h_min, zone.h_max, within,
                    kDraws);
        best = std::max(best, within);
      }
  EXPECT_LE(best, kDraws * 7 / 10);  // measured: 7 of 10 at best, most 4–6
}
