#include "replay_command.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "landsim/dds/cdr.hpp"
#include "landsim/dds/endpoints.hpp"
#include "landsim/dds/participant.hpp"
#include "landsim/sim/topic_recording.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {

namespace {

// One recorded topic published again: its writer, and what turns a recorded payload into a written sample.
struct Replayed {
  virtual ~Replayed() = default;
  virtual void write(const sim::RecordedMessage& m) = 0;
  virtual int matched() const = 0;
  virtual bool acknowledged(std::chrono::milliseconds timeout) = 0;
};

template <class T>
struct ReplayedTopic : Replayed {
  explicit ReplayedTopic(dds::Participant& p) : writer(p) {}
  void write(const sim::RecordedMessage& m) override {
    T sample = dds::deserialized<T>(m.data.data(), m.data.size());
    writer.write(sample);
  }
  int matched() const override { return writer.matched(); }
  bool acknowledged(std::chrono::milliseconds timeout) override { return writer.acknowledged(timeout); }
  dds::Writer<T> writer;
};

using Make = std::function<std::unique_ptr<Replayed>(dds::Participant&)>;
template <class T>
std::pair<const std::string, Make> entry() {
  return {dds::Topic<T>::name, [](dds::Participant& p) { return std::make_unique<ReplayedTopic<T>>(p); }};
}

// The topics a recording holds (services/recorder/topic_recorder.hpp): the lockstep's samples under their
// per-vehicle topics, and every other topic as it is.
const std::map<std::string, Make>& replayable() {
  static const std::map<std::string, Make> topics{
      entry<msg::VehicleState>(), entry<msg::AirData>(),       entry<msg::Controls>(),
      entry<msg::ShipState>(),    entry<msg::VehicleEnd>(),    entry<msg::Event>(),
      entry<msg::StepGrant>(),    entry<msg::RunConfig>(),     entry<msg::Summary>(),
      entry<msg::Progress>(),     entry<msg::ServiceLog>(),    entry<msg::OptimizationRequest>(),
      entry<msg::OptimizationReply>()};
  return topics;
}

}  // namespace

int replay(const ReplayOptions& o) {
  const std::string file = o.run + "/recording.db";
  if (!std::filesystem::exists(file))
    throw UsageError("'" + o.run + "' holds no recording (recording.db): give a run folder of landsim run");
  dds::install_signal_handlers();
  dds::Participant p(o.domain, dds::Member::me(std::nullopt, "replay", ""));
  std::map<long long, std::unique_ptr<Replayed>> writers;  // by the recording's topic id
  for (const auto& t : sim::recorded_topics(file)) {
    const auto it = replayable().find(t.name);
    if (it == replayable().end())
      throw std::runtime_error("SQLite database '" + file + "': topic '" + t.name + "' (" + t.type +
                               ") is not one of a run's");
    writers.emplace(t.id, it->second(p));
  }
  const auto matched = [&] {
    for (const auto& [id, w] : writers)
      if (w->matched() > 0) return true;
    return false;
  };
  // A reader that has just matched may not have matched us yet: a volatile reader of another implementation takes
  // samples from the first heartbeat it hears after its own match (Cyclone DDS), so the first ones would be lost.
  if (p.wait_until(matched, std::chrono::milliseconds(static_cast<long>(o.wait * 1000))))
    std::this_thread::sleep_for(std::chrono::seconds(1));
  if (!o.quiet) std::cerr << "landsim: replaying " << file << " on DDS domain " << o.domain << "\n";
  long long first = -1, count = 0;
  const auto start = std::chrono::steady_clock::now();
  sim::for_each_message(file, [&](const sim::RecordedMessage& m) {
    if (dds::stop_requested()) return;
    if (first < 0) first = m.timestamp;
    if (o.rate > 0)
      std::this_thread::sleep_until(start + std::chrono::nanoseconds(static_cast<long long>((m.timestamp - first) / o.rate)));
    writers.at(m.topic_id)->write(m);
    ++count;
  });
  for (auto& [id, w] : writers) w->acknowledged(std::chrono::milliseconds(static_cast<long>(o.wait * 1000)));
  if (!o.quiet) std::cerr << "landsim: " << count << " samples replayed\n";
  return dds::stop_requested() ? 130 : 0;
}

}  // namespace landsim::orchestrator
