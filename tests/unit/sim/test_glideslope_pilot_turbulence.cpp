// Issue 17, docs/specification.md §9: the compensatory glideslope pilot in the shared world
// (deploy/scenarios/shared_world.yaml's first vehicle: on the glideslope from 300 m, 60 s, moderate Dryden turbulence
// and 10 kt across the runway). In the crosswind alone he holds the path within 2 m; in the turbulence no parameters of
// [A]'s ranges (T_D, T1) with a gain from a tenth of the seed pilot's stability limit to it hold the path within 15 m
// in every draw, while the autoland's loops hold moderate turbulence within 5 m (docs/pilot-landing.md "The glideslope
// pilot in the shared world").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "landsim/sim/runner.hpp"
#include "landsim/sim/scenario.hpp"
#include "temp_files.hpp"

using namespace landsim;

namespace {

const std::string kFile = std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/shared_world.yaml";

// The largest glideslope deviation (gear 30…300 m) of the shared world's pilot with these parameters; `text` the
// scenario's, its turbulence seed replaced by `seed` when given.
double deviation(const std::string& text, const pilot::CompensatoryParameters& p, std::optional<int> seed) {
  const std::string world = seed ? edited(text, "seed: 44", "seed: " + std::to_string(*seed)) : text;
  sim::Scenario s = sim::parse_scenario(world, kFile);
  const sim::Vehicle v = s.vehicles.front();
  s.vehicles = {v};
  s.vehicles.front().pilot->glideslope = p;
  const sim::VehicleResult r = sim::run_in_process(s, [](const sim::Sample&) {}).vehicles.front();
  return r.reason == sim::EndReason::kDiverged ? 1e9 : r.approach.max_glideslope_deviation;
}

}  // namespace

TEST(GlideslopePilot, InTheSharedWorldsTurbulenceNoParametersOfTheSeedsRangesHoldThePath) {
  const std::string text = source_file("deploy/scenarios/shared_world.yaml");
  const std::string crosswind_only =
      edited(text, "  turbulence: {intensity: moderate, seed: 44}\n", "");
  const pilot::CompensatoryParameters seed_pilot{2.0, 0.2, 0.3, 0.0015};
  const double calm = deviation(crosswind_only, seed_pilot, std::nullopt);
  std::printf("the seed's pilot (T_D 2 s, T1 0.2 s, K 0.0015 rad/m) in the crosswind alone: within %.1f m\n", calm);
  EXPECT_LT(calm, 2.0);

  double best = 1e9;
  for (double td : {2.0, 0.5})       // the seed's lag and a fast one
    for (double t1 : {0.2, 0.5})     // the seed's lead and [A]'s largest
      for (double k : {0.0005, 0.0015, 0.003}) {  // rad/m: 0.003 oscillates ±25 m in calm air at T_D 2 s
        double worst = 0;
        std::printf("T_D %.1f s, T1 %.1f s, K %.4f rad/m:", td, t1, k);
        for (int seed : {44, 1, 2}) {
          const double d = deviation(text, {td, t1, 0.3, k}, seed);
          std::printf(d > 1e8 ? " diverged" : " %.1f m", d);
          worst = std::max(worst, d);
        }
        std::printf("\n");
        best = std::min(best, worst);
      }
  std::printf("the best parameters' worst draw: %.1f m\n", best);
  EXPECT_GT(best, 15.0);  // measured: 21.3 m (T_D 0.5 s, T1 0.5 s, K 0.0005 rad/m)

  // The autoland's loops in moderate turbulence (deploy/scenarios/autoland_turbulence.yaml).
  const sim::Scenario autoland =
      sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/autoland_turbulence.yaml");
  const sim::VehicleResult a = sim::run_in_process(autoland, [](const sim::Sample&) {}).vehicles.front();
  std::printf("the autoland in moderate turbulence: within %.1f m\n", a.approach.max_glideslope_deviation);
  EXPECT_LT(a.approach.max_glideslope_deviation, 5.0);
}
