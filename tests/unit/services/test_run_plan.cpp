// A distributed run's plan (services/orchestrator/run/run_plan.hpp), computed as data before anything starts: which
// services start here and which elsewhere, their command lines, the manifest — no participant, no process.
#include <gtest/gtest.h>

#include <algorithm>

#include "landsim/sim/scenario.hpp"
#include "run_plan.hpp"
#include "usage_error.hpp"

using namespace landsim;

namespace {

sim::Scenario shared_world() { return sim::load_scenario(std::string(LANDSIM_SOURCE_DIR) + "/deploy/scenarios/shared_world.yaml"); }

orchestrator::DistributedOptions options() {
  orchestrator::DistributedOptions o;
  o.out = "/tmp/landsim-plan-test/world";
  o.domain = 7;
  return o;
}

bool has(const std::vector<std::string>& args, const std::string& option, const std::string& value) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == option && args[i + 1] == value) return true;
  return false;
}

TEST(RunPlan, EveryServiceOfTheWorldStartsHereOnTheRunsDomainWithItsId) {
  const auto plan = orchestrator::plan_run(shared_world(), options());
  EXPECT_EQ(plan.domain, 7);
  EXPECT_TRUE(plan.elsewhere.empty());
  EXPECT_EQ(orchestrator::names(plan.services, false), "plant, atmosphere, ship, autopilot, pilot, recorder");
  EXPECT_EQ(plan.run_id.rfind("world-", 0), 0u) << plan.run_id;
  for (const auto& l : plan.services) {
    EXPECT_FALSE(l.elsewhere) << l.name();
    EXPECT_TRUE(has(l.args, "--domain", "7")) << l.command_line();
    EXPECT_TRUE(has(l.args, "--run", plan.run_id)) << l.command_line();
    EXPECT_TRUE(has(l.args, "--scenario", plan.scenario)) << l.command_line();
  }
  ASSERT_GE(plan.manifest.size(), 4u);
  EXPECT_EQ(plan.manifest[0], "domain 7");
  EXPECT_EQ(plan.manifest[1], "run " + plan.run_id);
  EXPECT_EQ(plan.manifest[2], "services plant atmosphere ship autopilot pilot recorder");
  EXPECT_EQ(plan.manifest[3], "started elsewhere none");
}

TEST(RunPlan, AServiceWithoutIsWaitedForAndNamedInTheManifest) {
  auto o = options();
  o.without = {"atmosphere"};
  const auto plan = orchestrator::plan_run(shared_world(), o);
  ASSERT_EQ(plan.elsewhere.size(), 1u);
  EXPECT_EQ(landsim::dds::role_name(plan.elsewhere[0]), std::string("atmosphere"));
  const auto atmosphere = std::find_if(plan.services.begin(), plan.services.end(),
                                       [](const auto& l) { return l.name() == "atmosphere"; });
  ASSERT_NE(atmosphere, plan.services.end());
  EXPECT_TRUE(atmosphere->elsewhere);
  EXPECT_EQ(plan.option, "--without atmosphere");
  EXPECT_EQ(plan.manifest[3], "started elsewhere atmosphere (--without atmosphere)");
}

TEST(RunPlan, AServiceTheRunDoesNotHaveIsAUsageError) {
  auto o = options();
  o.without = {"radar"};
  EXPECT_THROW(orchestrator::plan_run(shared_world(), o), orchestrator::UsageError);
}

TEST(RunPlan, OverHostsTheOtherHostsServicesAreStartedThereAndTheirLogsAwaited) {
  auto o = options();
  o.domain = -1;  // the deployment's
  o.deployment = std::string(LANDSIM_SOURCE_DIR) + "/deploy/deployments/split_vehicles.yaml";
  const auto plan = orchestrator::plan_run(shared_world(), o);
  EXPECT_EQ(plan.domain, 0);
  EXPECT_EQ(plan.hosts.size(), 2u) << "plant_host and world_host send their logs";
  EXPECT_TRUE(plan.topology.has(landsim::dds::Role::host));
  EXPECT_EQ(orchestrator::names(plan.services, false), "plant, autopilot, pilot, recorder") << "crew_host's share";
  EXPECT_EQ(orchestrator::names(plan.services, true), "plant, atmosphere, ship, autopilot");
  EXPECT_EQ(plan.manifest.back().rfind("deployment " + o.deployment + " (orchestrator on crew_host)", 0), 0u)
      << plan.manifest.back();
}

}  // namespace
