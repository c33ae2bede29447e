#pragma once
// The plant's progress for the orchestrator's grants (issue 14, docs/topic-contract.md "Progress"): for each vehicle
// still flying, the last step whose state is out. Written every kEvery steps of the slowest vehicle, when a vehicle
// waits for a grant (the orchestrator then learns at once what it waits for: a checkpoint's boundary, the paced
// grants of --realtime, a small --window), and when nothing has been said for kQuiet (a stalled run's message
// names the exact step) — instead of the orchestrator reading every state batch, its fifth reader.
#include <algorithm>
#include <chrono>
#include <climits>
#include <map>

#include "landsim/dds/endpoints.hpp"
#include "vehicle_run.hpp"

namespace landsim::services {

class ProgressReport {
 public:
  static constexpr long kEvery = 5;  // steps: well inside half the default window of 20
  static constexpr std::chrono::milliseconds kQuiet{50};

  explicit ProgressReport(landsim::dds::Participant& p) : writer_(p) {}

  // A report that only time makes due (under the participant's lock: the plant's wait predicate asks it).
  bool overdue(const std::map<unsigned, VehicleRun>& runs) const {
    return std::chrono::steady_clock::now() - sent_at_ >= kQuiet && changed(runs);
  }

  // After a turn of the plant's loop, `granted` the grant's step_max: the report, when one is due.
  void after_turn(const std::map<unsigned, VehicleRun>& runs, long granted) {
    long slowest = LONG_MAX;
    bool waits = false;
    for (const auto& [id, r] : runs)
      if (flying(r)) {
        slowest = std::min(slowest, out_step(r));
        waits = waits || (!r.published && r.k > granted);
      }
    if (slowest == LONG_MAX) return;
    if (slowest < slowest_sent_ + kEvery && !waits && std::chrono::steady_clock::now() - sent_at_ < kQuiet) return;
    if (!changed(runs)) return;
    landsim::msg::Progress m;
    for (const auto& [id, r] : runs) {
      if (!flying(r)) continue;
      landsim::msg::VehicleStep v;
      v.vehicle(id);
      v.step(out_step(r));
      m.items().push_back(v);
      sent_[id] = out_step(r);
      if (m.items().size() == landsim::dds::kBatchItems) writer_.write(m), m.items().clear();
    }
    if (!m.items().empty()) writer_.write(m);
    slowest_sent_ = slowest;
    sent_at_ = std::chrono::steady_clock::now();
  }

 private:
  static bool flying(const VehicleRun& r) { return r.started && !r.done; }
  static long out_step(const VehicleRun& r) { return r.published ? r.k : r.k - 1; }
  bool changed(const std::map<unsigned, VehicleRun>& runs) const {
    return std::any_of(runs.begin(), runs.end(), [&](const auto& e) {
      const auto it = sent_.find(e.first);
      return flying(e.second) && (it == sent_.end() || it->second != out_step(e.second));
    });
  }

  landsim::dds::Writer<landsim::msg::Progress> writer_;
  std::map<unsigned, long> sent_;
  long slowest_sent_ = -1;
  std::chrono::steady_clock::time_point sent_at_{};
};

}  // namespace landsim::services
