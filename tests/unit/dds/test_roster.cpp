// The roster (libs/dds roster.hpp, docs/topic-contract.md "Ownership and liveness"): who owns a role in a run,
// whose samples a process takes, and what it learns when someone comes twice or goes — from discovery's news
// alone (no DDS traffic here).
#include <gtest/gtest.h>

#include "landsim/dds/roster.hpp"

namespace {

using landsim::dds::Departure;
using landsim::dds::Member;
using landsim::dds::Notice;
using landsim::dds::Role;
using landsim::dds::Roster;
using landsim::dds::Verdict;

landsim::dds::ParticipantId id(std::uint8_t n) { return {n}; }

Member member(Role role, long pid, const std::string& run = "run-1", std::vector<unsigned> vehicles = {}) {
  Member m;
  m.role = role;
  m.name = landsim::dds::role_name(role);
  m.run = run;
  m.pid = pid;
  m.since = 1000 + pid;  // started in pid order
  m.vehicles = std::move(vehicles);
  return m;
}

constexpr const char* kAir = "landsim/air_data_batch";
constexpr const char* kControls = "landsim/controls_batch";
constexpr const char* kGrant = "landsim/step_grant";

TEST(Member, TravelsInUserDataAndBack) {
  Member m = member(Role::plant, 42, "demo-0a1b2c3d", {1, 3});
  m.host = "host-a";
  const auto back = landsim::dds::member_of(landsim::dds::user_data(m));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->role, Role::plant);
  EXPECT_EQ(back->name, "plant");
  EXPECT_EQ(back->run, "demo-0a1b2c3d");
  EXPECT_EQ(back->host, "host-a");
  EXPECT_EQ(back->pid, 42);
  EXPECT_EQ(back->since, 1042);
  EXPECT_EQ(back->vehicles, (std::vector<unsigned>{1, 3}));
  const std::string foreign = "some other vendor's user data";
  EXPECT_FALSE(landsim::dds::member_of({foreign.begin(), foreign.end()}).has_value());
  EXPECT_FALSE(landsim::dds::member_of({}).has_value());
}

TEST(Roster, TakesOnlyWhatTheOwnerOfAWritingRoleWrites) {
  Roster plant(member(Role::plant, 20));
  plant.arrived(id(1), member(Role::orchestrator, 10));
  plant.arrived(id(2), member(Role::atmosphere, 21));
  plant.arrived(id(3), member(Role::autopilot, 22));
  plant.arrived(id(4), std::nullopt);                            // no landsim user data
  plant.arrived(id(5), member(Role::atmosphere, 23, "run-2"));   // another run's
  EXPECT_EQ(plant.writer(id(2), kAir), Verdict::accepted);
  EXPECT_EQ(plant.writer(id(3), kControls), Verdict::accepted);
  EXPECT_EQ(plant.writer(id(1), kGrant), Verdict::accepted);
  EXPECT_EQ(plant.writer(id(2), kControls), Verdict::refused);  // the atmosphere does not write controls
  EXPECT_EQ(plant.writer(id(4), kControls), Verdict::refused);
  EXPECT_EQ(plant.writer(id(5), kAir), Verdict::refused);
  EXPECT_EQ(plant.writer(id(9), kAir), Verdict::unknown);       // not discovered yet: kept until it is
  EXPECT_EQ(plant.writer(id(4), "landsim/optimization_request"), Verdict::accepted);  // trajopt's topics are open
}

TEST(Roster, TheOlderClaimantOwnsARoleAndTheSecondIsRefusedAndNamed) {
  Roster plant(member(Role::plant, 20));
  plant.arrived(id(2), member(Role::atmosphere, 21));
  plant.take_notices();
  plant.arrived(id(7), member(Role::atmosphere, 77));
  EXPECT_EQ(plant.writer(id(7), kAir), Verdict::refused);
  EXPECT_EQ(plant.writer(id(2), kAir), Verdict::accepted);
  const auto notices = plant.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].kind, Notice::Kind::duplicate);
  EXPECT_EQ(notices[0].who.pid, 77);
  EXPECT_EQ(notices[0].owner.pid, 21);
  EXPECT_NE(notices[0].text().find("a second 'atmosphere'"), std::string::npos) << notices[0].text();
  // Discovery's order does not matter: the older one owns the role wherever it is seen first.
  Roster autopilot(member(Role::autopilot, 30));
  autopilot.arrived(id(7), member(Role::atmosphere, 77));
  autopilot.arrived(id(2), member(Role::atmosphere, 21));
  EXPECT_EQ(autopilot.writer(id(7), kAir), Verdict::refused);
  EXPECT_EQ(autopilot.writer(id(2), kAir), Verdict::accepted);
}

TEST(Roster, PlantsOfDisjointVehiclesBothOwnTheirs) {
  Roster pilot(member(Role::pilot, 40));
  pilot.arrived(id(1), member(Role::plant, 11, "run-1", {1, 2}));
  pilot.arrived(id(2), member(Role::plant, 12, "run-1", {3}));
  pilot.arrived(id(3), member(Role::plant, 13, "run-1", {2}));  // vehicle 2 again
  EXPECT_EQ(pilot.writer(id(1), "landsim/vehicle_state_batch"), Verdict::accepted);
  EXPECT_EQ(pilot.writer(id(2), "landsim/vehicle_state_batch"), Verdict::accepted);
  EXPECT_EQ(pilot.writer(id(3), "landsim/vehicle_state_batch"), Verdict::refused);
}

TEST(Roster, AProcessThatFindsAnOlderClaimantOfItsRoleKnowsItIsTheSecond) {
  Roster late(member(Role::ship, 90));
  late.arrived(id(1), member(Role::ship, 31));
  EXPECT_TRUE(late.i_am_duplicate());
  const auto notices = late.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].who.pid, 90);
  EXPECT_EQ(notices[0].owner.pid, 31);
}

TEST(Roster, OneRunPerDomainASecondOrchestratorIsRefusedWhateverItsRun) {
  Roster second(member(Role::orchestrator, 50, "run-2"));
  second.arrived(id(1), member(Role::orchestrator, 10, "run-1"));
  EXPECT_TRUE(second.i_am_duplicate());
  Roster plant(member(Role::plant, 20, ""));  // started by hand without --run: joins the run it meets
  plant.arrived(id(1), member(Role::orchestrator, 10, "run-1"));
  plant.arrived(id(2), member(Role::orchestrator, 50, "run-2"));
  EXPECT_EQ(plant.me().run, "run-1");
  EXPECT_EQ(plant.writer(id(1), kGrant), Verdict::accepted);
  EXPECT_EQ(plant.writer(id(2), kGrant), Verdict::refused);
}

TEST(Roster, AMemberOfTheRunThatGoesIsANoticeAndItsLeaseIsNamed) {
  Roster orchestrator(member(Role::orchestrator, 10));
  orchestrator.arrived(id(1), member(Role::plant, 11));
  orchestrator.arrived(id(2), member(Role::plant, 12));  // refused: its going is no loss
  orchestrator.arrived(id(3), std::nullopt);
  orchestrator.take_notices();
  orchestrator.departed(id(2), Departure::left);
  orchestrator.departed(id(3), Departure::lease_expired);
  EXPECT_TRUE(orchestrator.take_notices().empty());
  orchestrator.departed(id(1), Departure::lease_expired);
  const auto notices = orchestrator.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].kind, Notice::Kind::gone);
  EXPECT_EQ(notices[0].text(),
            "'plant' (pid 11 on ) stopped answering: its DDS lease ran out (stopped, hung, crashed or unreachable)");
  EXPECT_FALSE(orchestrator.owner(Role::plant).has_value());
}

TEST(Roster, ARefusedWriterIsNamedOncePerTopic) {
  Roster plant(member(Role::plant, 20));
  plant.arrived(id(4), std::nullopt);
  plant.refused(id(4), kControls);
  plant.refused(id(4), kControls);
  const auto notices = plant.take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].kind, Notice::Kind::refused_writer);
  EXPECT_NE(notices[0].text().find("landsim/controls_batch"), std::string::npos);
}

}  // namespace
