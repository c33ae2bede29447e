// Scenario overrides by key path and the campaign file's draws (docs/scenario-file.md "Overrides",
// docs/campaigns.md "The campaign file", "Seeds").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "landsim/sim/campaign_draw.hpp"
#include "landsim/sim/campaign_file.hpp"
#include "landsim/sim/input_error.hpp"
#include "landsim/sim/scenario_overrides.hpp"
#include "temp_files.hpp"

namespace {

using namespace landsim;
using namespace landsim::sim;

const std::string kBase = std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/campaign_base.yaml";

Scenario with(const std::vector<Override>& o) {
  return parse_scenario(apply_overrides(source_file("deploy/scenarios/campaign_base.yaml"), kBase, o), kBase);
}

TEST(ScenarioOverrides, KeyPathsPickMappingsAndListElements) {
  const Scenario s = with({{"end.time", "90 s", "test"},
                           {"vehicles[2].autoland.flare_height", "12 m", "test"},
                           {"vehicles[pilot].pilot.flare_height", "30 m", "test"},
                           {"vehicles[*].pilot.glideslope.delay", "0.4 s", "test"}});
  EXPECT_EQ(s.end_time, 90.0);
  EXPECT_EQ(s.vehicles[1].autoland->flare.height, 12.0);
  EXPECT_EQ(s.vehicles[0].autoland->flare.height, 15.0);  // the others' stay
  EXPECT_EQ(s.vehicles[2].pilot->flare_law.height, 30.0);
  // [*]: every vehicle that has the path (the pilot and the takeover), not the autolands.
  EXPECT_DOUBLE_EQ(s.vehicles[2].pilot->glideslope.tau, 0.4);
  EXPECT_DOUBLE_EQ(s.vehicles[3].pilot->glideslope.tau, 0.4);
  EXPECT_FALSE(s.vehicles[0].pilot);
}

TEST(ScenarioOverrides, AnOffsetIsAddedToEachVehiclesOwnValueInItsUnit) {
  const Scenario s = with({{"vehicles[*].initial.trim.x", "-100 m", "test", true}});
  EXPECT_DOUBLE_EQ(s.vehicles[0].trim->x, -5600.0);
  EXPECT_DOUBLE_EQ(s.vehicles[2].trim->x, -2962.0);
  try {
    with({{"vehicles[*].initial.trim.x", "-100 ft", "campaign.yaml:9", true}});
    FAIL() << "an offset in another unit is refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("campaign.yaml:9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("give the offset in its unit"), std::string::npos) << e.what();
  }
}

TEST(ScenarioOverrides, KeptVehiclesAndAnAbsoluteAircraftMakeATextThatRunsAnywhere) {
  const std::string text =
      apply_overrides(source_file("deploy/scenarios/campaign_base.yaml"), kBase, {}, {"takeover", "pilot"});
  const auto dir = test_folder_path();
  std::filesystem::create_directories(dir);
  const Scenario s = parse_scenario(text, (dir / "elsewhere.yaml").string());
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[0].name, "takeover");  // in the order asked
  EXPECT_EQ(s.vehicles[1].name, "pilot");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioOverrides, BadPathsAreNamed) {
  const std::string text = source_file("deploy/scenarios/campaign_base.yaml");
  const auto message = [&](const Override& o) {
    try {
      (void)apply_overrides(text, kBase, {o});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message({"vehicles[9].name", "x", "--set"}).find("has 4 elements, not a [9]"), std::string::npos);
  EXPECT_NE(message({"vehicles[nobody].name", "x", "--set"}).find("no element named 'nobody'"), std::string::npos);
  EXPECT_NE(message({"atmosphere..wind", "x", "--set"}).find("empty part"), std::string::npos);
  EXPECT_NE(message({"atmosphere.wind", "3", "--set"}).find("is a mapping"), std::string::npos);
  EXPECT_EQ(find_key(text, kBase, "atmosphere.wind.speed").found, true);
  EXPECT_EQ(find_key(text, kBase, "atmosphere.wind.gust").found, false);
  EXPECT_EQ(find_key(text, kBase, "vehicles[*].takeover.height").found, true);
  EXPECT_THROW(parse_override("no-equals-sign"), InputError);
}

Dispersion dispersion(DistributionKind kind, double a, double b, double low = 0, double high = 0) {
  Dispersion d;
  d.key = "k";
  d.distribution.kind = kind;
  d.distribution.mean = a, d.distribution.sigma = b, d.distribution.low = low, d.distribution.high = high;
  if (kind == DistributionKind::kUniform || kind == DistributionKind::kUniformInteger)
    d.distribution.low = a, d.distribution.high = b;
  d.distribution.unit = kind == DistributionKind::kUniformInteger ? "" : "m/s";
  return d;
}

// The inverse distribution functions over many independent draws: their moments and bounds.
TEST(CampaignDraw, DistributionsHaveTheirMomentsAndBounds) {
  constexpr int kN = 20000;
  const auto moments = [&](const Dispersion& d, double* lo, double* hi) {
    double sum = 0, squares = 0;
    *lo = 1e300, *hi = -1e300;
    for (int i = 0; i < kN; ++i) {
      const double x = *draw(d, uniform_draw(run_seed(7, i), d.key)).number;
      sum += x, squares += x * x, *lo = std::min(*lo, x), *hi = std::max(*hi, x);
    }
    const double mean = sum / kN;
    return std::pair{mean, std::sqrt(squares / kN - mean * mean)};
  };
  double lo = 0, hi = 0;
  auto [m, s] = moments(dispersion(DistributionKind::kNormal, 5, 2), &lo, &hi);
  EXPECT_NEAR(m, 5, 0.05);
  EXPECT_NEAR(s, 2, 0.05);
  std::tie(m, s) = moments(dispersion(DistributionKind::kUniform, 2, 8), &lo, &hi);
  EXPECT_NEAR(m, 5, 0.05);
  EXPECT_NEAR(s, 6 / std::sqrt(12.0), 0.05);
  EXPECT_GE(lo, 2);
  EXPECT_LE(hi, 8);
  std::tie(m, s) = moments(dispersion(DistributionKind::kTruncatedNormal, 5, 3, 0, 12), &lo, &hi);
  EXPECT_GE(lo, 0);
  EXPECT_LE(hi, 12);
  EXPECT_GT(m, 5);  // more cut below than above
  std::tie(m, s) = moments(dispersion(DistributionKind::kUniformInteger, 1, 6), &lo, &hi);
  EXPECT_EQ(lo, 1);
  EXPECT_EQ(hi, 6);
  EXPECT_NEAR(m, 3.5, 0.05);

  Dispersion choice;
  choice.key = "c";
  choice.distribution.kind = DistributionKind::kChoice;
  choice.distribution.values = {"light", "moderate"};
  choice.distribution.weights = {3, 1};
  std::map<std::string, int> counts;
  for (int i = 0; i < kN; ++i) ++counts[draw(choice, uniform_draw(run_seed(7, i), "c")).text];
  EXPECT_NEAR(counts["moderate"] / static_cast<double>(kN), 0.25, 0.01);
}

TEST(CampaignDraw, ARunsValuesComeFromItsIndexAloneAndEachKeyHasItsOwnStream) {
  const Campaign c = load_campaign(std::string(LANDSIM_SOURCE_DIR) + "/deploy/campaigns/four_variants.yaml");
  ASSERT_EQ(c.runs, 40);
  ASSERT_EQ(c.variants.size(), 4u);
  const auto a = draw_run(c, 17), b = draw_run(c, 17), other = draw_run(c, 18);
  ASSERT_EQ(a.size(), c.dispersions.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].text, b[i].text);
  EXPECT_NE(a[0].text, other[0].text);
  EXPECT_LT(run_seed(c.seed, 17), 1ull << 53);
  // Dropping a dispersion moves no other.
  Campaign fewer = c;
  fewer.dispersions.erase(fewer.dispersions.begin());
  const auto f = draw_run(fewer, 17);
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_EQ(f[i].text, a[i + 1].text);
  // The text holds the number exactly (%.17g): the scenario reads back the drawn double.
  EXPECT_EQ(std::stod(a[0].text), *a[0].number);
}

// deploy/campaigns/demo_turbulence.yaml (docs/pilot-landing.md, "make demo"): make demo's world, its turbulence seed
// the only dispersion, every vehicle a variant.
TEST(CampaignFile, TheDemoCampaignDrawsOnlyTheTurbulenceSeed) {
  const Campaign c = load_campaign(std::string(LANDSIM_SOURCE_DIR) + "/deploy/campaigns/demo_turbulence.yaml");
  EXPECT_EQ(c.runs, 40);
  ASSERT_EQ(c.dispersions.size(), 1u);
  EXPECT_EQ(c.variants.size(), 4u);
  const auto a = draw_run(c, 0), b = draw_run(c, 1);
  EXPECT_NE(a[0].text, b[0].text);
  EXPECT_EQ(std::stod(a[0].text), std::floor(std::stod(a[0].text)));  // a seed is an integer
}

}  // namespace
