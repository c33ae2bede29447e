// Participant::serve (issue 14, docs/performance.md "Turns on arrival"): a service's turns run on the middleware's thread
// of the sample that makes them due, in order, never overlapping; what a turn throws, or a wait inside a turn on
// arrival, ends serve() with the error on the serving thread. Two participants of one process on a domain of their
// own (shared memory and loopback), as the plant and an autopilot.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "landsim/dds/endpoints.hpp"

using namespace landsim;
using landsim::dds::Role;

namespace {

// The project's profile with histories of 1000 samples on the step topics (5120000 in deploy/dds/landsim.xml), so
// that a full one is reached in a test, and no intraprocess delivery: a service's samples come through the
// transport's thread, as between the run's processes (within one process Fast DDS would run the reader's listener,
// and so a turn on arrival, on the writing thread). For every test of this program, before its first participant.
class SmallHistories : public ::testing::Environment {
 public:
  void SetUp() override {
    std::ifstream in(std::string(LANDSIM_SOURCE_DIR) + "/deploy/dds/landsim.xml");
    std::stringstream text;
    text << in.rdbuf();
    std::string xml = text.str();
    const std::pair<std::string, std::string> smaller[] = {
        {"<max_samples>5120000</max_samples>", "<max_samples>1000</max_samples>"},
        {"<max_instances>1024</max_instances>", "<max_instances>1</max_instances>"},  // one vehicle
        {"<max_samples_per_instance>5000</max_samples_per_instance>", "<max_samples_per_instance>1000</max_samples_per_instance>"}};
    for (const auto& [from, to] : smaller)
      for (auto at = xml.find(from); at != std::string::npos; at = xml.find(from)) xml.replace(at, from.size(), to);
    xml.replace(xml.find("<profiles>"), 0, "<library_settings><intraprocess_delivery>OFF</intraprocess_delivery></library_settings>\n");
    file_ = std::filesystem::temp_directory_path() / ("landsim-serve-" + std::to_string(getpid()) + ".xml");
    std::ofstream(file_) << xml;
    setenv("LANDSIM_DDS_PROFILE", file_.c_str(), 1);
  }
  void TearDown() override { std::filesystem::remove(file_); }

 private:
  std::filesystem::path file_;
};
const auto* const kSmallHistories = ::testing::AddGlobalTestEnvironment(new SmallHistories);

struct Pair {
  int domain = landsim::dds::reserve_domain();
  landsim::dds::Participant plant{domain, landsim::dds::Member::me(Role::plant, "plant", "serve-test")};
  landsim::dds::Participant autopilot{domain, landsim::dds::Member::me(Role::autopilot, "autopilot", "serve-test")};
  landsim::dds::BatchWriter<landsim::msg::VehicleState> states{plant};
  landsim::dds::BatchReader<landsim::msg::Controls> controls{plant};
  landsim::dds::BatchReader<landsim::msg::VehicleState> states_in{autopilot};
  landsim::dds::BatchWriter<landsim::msg::Controls> controls_out{autopilot};

  Pair() {
    const bool matched = plant.wait_until(
        [&] { return states.matched() >= 1 && controls.matched() >= 1 && states_in.matched() >= 1 && controls_out.matched() >= 1; },
        std::chrono::seconds(20));
    if (!matched) throw std::runtime_error("the two participants did not match in 20 s");
  }
  void send_state(long step) {
    landsim::msg::VehicleState s;
    s.vehicle(1);
    s.step(step);
    states.write(s);
    states.send();
  }
};

}  // namespace

TEST(Serve, TurnsRunOnTheArrivalsThreadInOrderAndAnswerEveryStep) {
  Pair p;
  constexpr long kSteps = 200;
  std::vector<long> answered;
  std::atomic<int> turns_elsewhere{0}, in_turn{0}, overlaps{0};
  auto serving = std::async(std::launch::async, [&] {
    const auto me = std::this_thread::get_id();
    std::deque<landsim::msg::VehicleState> batch;
    p.autopilot.serve([&] { return !p.states_in.pending().empty(); },
                      [&] {
                        if (in_turn.fetch_add(1) != 0) ++overlaps;
                        if (std::this_thread::get_id() != me) ++turns_elsewhere;
                        {
                          std::lock_guard<std::mutex> lock(p.autopilot.mutex());
                          batch.swap(p.states_in.pending());
                        }
                        for (const auto& s : batch) {
                          answered.push_back(s.step());
                          landsim::msg::Controls c;
                          c.vehicle(s.vehicle());
                          c.step(s.step());
                          p.controls_out.write(c);
                        }
                        batch.clear();
                        in_turn.fetch_sub(1);
                        return answered.size() < static_cast<size_t>(kSteps);
                      },
                      true);
  });
  // Lockstep as the plant does it: step k + 1 goes once the answer to k came.
  for (long k = 0; k < kSteps; ++k) {
    p.send_state(k);
    bool got = false;
    ASSERT_TRUE(p.plant.wait_until(
        [&] {
          for (const auto& c : p.controls.pending()) got = got || c.step() == k;
          p.controls.pending().clear();
          return got;
        },
        std::chrono::seconds(10)))
        << "no answer to step " << k;
  }
  ASSERT_EQ(serving.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "serve() did not end";
  serving.get();
  ASSERT_EQ(answered.size(), static_cast<size_t>(kSteps));
  for (long k = 0; k < kSteps; ++k) EXPECT_EQ(answered[k], k);
  EXPECT_EQ(overlaps.load(), 0);
  // Most turns ran where the samples arrived (the serving thread runs one when a timer or a match finds it due).
  EXPECT_GT(turns_elsewhere.load(), kSteps / 2) << "turns on the middleware's thread: " << turns_elsewhere.load();
}

TEST(Serve, WhatATurnOnArrivalThrowsEndsServeOnTheServingThread) {
  Pair p;
  auto serving = std::async(std::launch::async, [&] {
    p.autopilot.serve([&] { return !p.states_in.pending().empty(); },
                      [&]() -> bool { throw std::runtime_error("the model diverged at step 3"); }, true);
  });
  p.send_state(3);
  ASSERT_EQ(serving.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "serve() did not end";
  try {
    serving.get();
    FAIL() << "serve() returned without the turn's error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the model diverged at step 3");
  }
}

TEST(Serve, AWaitInsideATurnOnArrivalIsRefused) {
  Pair p;
  auto serving = std::async(std::launch::async, [&] {
    p.autopilot.serve([&] { return !p.states_in.pending().empty(); },
                      [&] {
                        // On the arrival's thread: a wait there would wait for what only that thread delivers.
                        {
                          std::lock_guard<std::mutex> lock(p.autopilot.mutex());
                          p.states_in.pending().clear();
                        }
                        if (landsim::dds::Participant::in_arrival_turn())
                          p.autopilot.wait_until([] { return false; }, std::chrono::seconds(1));
                        return true;
                      },
                      true);
  });
  // A turn the serving thread runs (a timer found the state) waits for the next state.
  for (long k = 0; k < 100 && serving.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready; ++k) p.send_state(k);
  ASSERT_EQ(serving.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "serve() did not end";
  EXPECT_THROW(serving.get(), std::logic_error);
}

TEST(Serve, WithoutOnArrivalEveryTurnRunsOnTheServingThread) {
  Pair p;
  std::atomic<int> elsewhere{0};
  int turns = 0;
  auto serving = std::async(std::launch::async, [&] {
    const auto me = std::this_thread::get_id();
    p.autopilot.serve(
        [&] {
          const bool any = !p.states_in.pending().empty();
          p.states_in.pending().clear();
          return any;
        },
        [&] {
          if (std::this_thread::get_id() != me) ++elsewhere;
          return ++turns < 3;
        },
        false);
  });
  for (long k = 0; k < 3; ++k) {
    p.send_state(k);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(serving.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "serve() did not end";
  serving.get();
  EXPECT_EQ(turns, 3);
  EXPECT_EQ(elsewhere.load(), 0);
}

// A turn on arrival that writes into a full history (the plant acknowledges nothing while its reader is held up: its
// participant's lock is taken here) keeps its samples back; the serving thread sends them once the plant reads
// again. Nothing is lost or reordered, and nothing stalls for good. Two controls a state, each its own sample, pass
// the 1000 unacknowledged samples the writer keeps here (SmallHistories).
TEST(Serve, WhatATurnOnArrivalCannotSendGoesLaterFromTheServingThreadInOrder) {
  Pair p;
  constexpr long kSteps = 700;
  std::atomic<long> answered{0};
  std::atomic<bool> done{false};
  long held_up = 0;  // the states answered while the plant read nothing
  auto serving = std::async(std::launch::async, [&] {
    std::deque<landsim::msg::VehicleState> batch;
    p.autopilot.serve([&] { return done.load() || !p.states_in.pending().empty(); },
                      [&] {
                        {
                          std::lock_guard<std::mutex> lock(p.autopilot.mutex());
                          batch.swap(p.states_in.pending());
                        }
                        for (const auto& s : batch)
                          for (long half = 0; half < 2; ++half) {
                            landsim::msg::Controls c;
                            c.vehicle(1);
                            c.step(2 * s.step() + half);
                            p.controls_out.write(c);
                            p.controls_out.send();
                          }
                        answered += static_cast<long>(batch.size());
                        batch.clear();
                        return !done.load();
                      },
                      true);
  });
  {
    std::lock_guard<std::mutex> hold(p.plant.mutex());
    for (long k = 0; k < kSteps; ++k) p.send_state(k);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    held_up = answered.load();
  }
  std::vector<long> got;
  const bool all = p.plant.wait_until(
      [&] {
        for (const auto& c : p.controls.pending()) got.push_back(c.step());
        p.controls.pending().clear();
        return got.size() >= static_cast<size_t>(2 * kSteps);
      },
      std::chrono::seconds(60));
  done = true;
  p.autopilot.notify();
  ASSERT_EQ(serving.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "serve() did not end";
  serving.get();
  // The history was full: the turns stopped behind it (else this test did not test what it says).
  EXPECT_LT(held_up, kSteps) << "every state was answered while the plant read nothing";
  ASSERT_TRUE(all) << got.size() << " controls of " << 2 * kSteps << " came; " << answered.load() << " states answered";
  for (long i = 0; i < 2 * kSteps; ++i) ASSERT_EQ(got[i], i) << "controls out of order at " << i;
}
