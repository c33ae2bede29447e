#pragma once
// `landsim run --replay ship=RUN_DIR` (issue 16, docs/recording.md): the ship's states of a recorded run stand in
// for the ship model — each step's ShipState as the recording holds it (services/recorder/topic_recorder.hpp), the
// same bytes the recorded run's ship wrote. A step the recording lacks, or one at another time (another frame), stops
// the ship naming the file and the step.
#include <map>
#include <stdexcept>
#include <string>

#include "landsim/dds/cdr.hpp"
#include "landsim/sim/topic_recording.hpp"
#include "ship.h"

namespace landsim::services {

class RecordedShip {
 public:
  explicit RecordedShip(const std::string& run_dir) : file_(run_dir + "/recording.db") {
    for (const auto& t : sim::recorded_topics(file_))
      if (t.name == landsim::dds::Topic<landsim::msg::ShipState>::name)
        sim::for_each_message(file_, [&](const sim::RecordedMessage& m) {
          auto s = landsim::dds::deserialized<landsim::msg::ShipState>(m.data.data(), m.data.size());
          states_.emplace(static_cast<long>(s.step()), s);
        }, t.id);
    if (states_.empty()) throw std::runtime_error("'" + file_ + "' holds no ship state (a run without a ship?)");
  }
  // The recorded state of step k, at time t of this run.
  landsim::msg::ShipState at(long k, double t) const {
    const auto it = states_.find(k);
    if (it == states_.end())
      throw std::runtime_error("'" + file_ + "' has the ship's states of steps " + std::to_string(states_.begin()->first) +
                               " to " + std::to_string(states_.rbegin()->first) + "; this run needs step " + std::to_string(k));
    if (it->second.t() != t)
      throw std::runtime_error("'" + file_ + "': the ship's state of step " + std::to_string(k) + " is at t = " +
                               std::to_string(it->second.t()) + " s, this run's step at t = " + std::to_string(t) +
                               " s (another frame)");
    return it->second;
  }

 private:
  std::string file_;
  std::map<long, landsim::msg::ShipState> states_;
};

}  // namespace landsim::services
