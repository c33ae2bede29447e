// The checkpoint formats (docs/runtime.md "Checkpoint and resume"): every double back bit for bit, a file that does
// not hold what is asked named with its line and field, the journal cut back to a checkpoint's length.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "landsim/sim/checkpoint_file.hpp"
#include "landsim/sim/input_error.hpp"
#include "landsim/sim/input_journal.hpp"
#include "landsim/sim/plant_checkpoint.hpp"
#include "temp_files.hpp"

using namespace landsim;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CheckpointFile, GivesBackEveryDoubleBitForBit) {
  const std::string path = write_temp("x.state", "");
  const double values[] = {0.1, -0.0, 1.0 / 3.0, std::numeric_limits<double>::denorm_min(), -1e300, 85.0735};
  {
    sim::CheckpointOut out(path);
    out.numbers("values", values, 6);
    out.text("message", "diverged at\nstep 3");
    out.optional_number("none", std::nullopt);
    out.commit();
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  sim::CheckpointIn in(path);
  double back[6];
  in.numbers("values", back, 6);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(same_bits(values[i], back[i])) << i;
  EXPECT_EQ(in.text("message"), "diverged at step 3");
  EXPECT_FALSE(in.optional_number("none"));
}

TEST(CheckpointFile, AFileThatDoesNotHoldTheFieldIsNamedWithItsLine) {
  const std::string path = write_temp("plant.state", "boundary 200\nvehicles 1\nvehicle 1\nstep x\n");
  try {
    sim::read_plant_checkpoint(path);
    FAIL() << "read";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "step");
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(CheckpointFile, ThePlantsStateComesBackWhole) {
  sim::PlantCheckpoint c;
  c.boundary = 400;
  sim::PlantVehicleCheckpoint v;
  v.vehicle = 3;
  v.step = 400;
  v.x = State::Constant(M_PI);
  v.x[kYg] = -0.0;
  v.flown = Controls::Constant(1.0 / 7.0);
  v.mode = "flare";
  v.engaged = sim::ControlRole::kPilot;
  v.takeover_time = 3.99;
  v.done = true;
  v.end_step = 398;
  v.end_reason = sim::EndReason::kTouchdown;
  c.vehicles.push_back(v);
  const std::string path = write_temp("plant.state", "");
  sim::write_plant_checkpoint(path, c);
  const sim::PlantCheckpoint back = sim::read_plant_checkpoint(path);
  ASSERT_EQ(back.vehicles.size(), 1u);
  const auto& b = back.vehicles.front();
  for (int i = 0; i < kStateSize; ++i) EXPECT_TRUE(same_bits(b.x[i], v.x[i])) << i;
  EXPECT_TRUE(same_bits(b.flown[2], v.flown[2]));
  EXPECT_EQ(b.mode, "flare");
  EXPECT_EQ(b.engaged, sim::ControlRole::kPilot);
  EXPECT_EQ(b.takeover_time, 3.99);
  // A touchdown state at 398 is answered by no control source: the last step answered is the one before.
  EXPECT_EQ(b.last_state_step(), 398);
  EXPECT_EQ(b.last_answered_step(), 397);
}

TEST(InputJournal, IsCutBackToTheCheckpointsLength) {
  const std::string path = write_temp("autopilot.journal", "");
  sim::ControlInputs in;
  in.x = State::Constant(0.1);
  in.air.wind = {1.0 / 3.0, 0, -2};
  in.air.density = 1.225;
  in.engaged = true;
  long length = 0;
  {
    sim::InputJournal j(path, 0);
    for (long k = 0; k < 3; ++k) {
      in.step = k;
      j.append(2, in);
    }
    length = j.flush();
    in.ship = ship::ShipState{0.5, {1, 2, 3}, {4, 5, 6}, 0.7, 0.8, {}};
    in.step = 3;
    j.append(2, in);
    j.flush();
  }
  {  // a ship in a seaway: its deck motion is journalled too (a replay flies the same moving deck)
    const std::string with_ship = path + ".ship";
    sim::InputJournal j(with_ship, 0);
    sim::ControlInputs s = in;
    s.ship = ship::ShipState{0.5, {1, 2, 3}, {4, 5, 6}, 0.7, 0.8, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}};
    j.append(1, s);
    const auto back = sim::read_journal(with_ship, j.flush());
    ASSERT_EQ(back.size(), 1u);
    ASSERT_TRUE(back[0].inputs.ship);
    EXPECT_EQ(back[0].inputs.ship->approach_heading, 0.8);
    EXPECT_EQ(back[0].inputs.ship->motion.heave, 0.1);
    EXPECT_EQ(back[0].inputs.ship->motion.touchdown_climb_rate, 0.8);
    std::filesystem::remove(with_ship);
  }
  {
    sim::InputJournal resumed(path, length);  // what followed the checkpoint goes
    EXPECT_EQ(resumed.flush(), length);
  }
  const auto entries = sim::read_journal(path, length);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[2].vehicle, 2);
  EXPECT_EQ(entries[2].inputs.step, 2);
  EXPECT_TRUE(entries[2].inputs.engaged);
  EXPECT_FALSE(entries[2].inputs.ship);
  EXPECT_TRUE(same_bits(entries[1].inputs.air.wind.x(), 1.0 / 3.0));
  EXPECT_THROW(sim::read_journal(path, length * 2), sim::InputError);
}

}  // namespace
