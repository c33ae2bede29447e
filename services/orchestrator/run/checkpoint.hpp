#pragma once
// The orchestrator's part of checkpoint and resume (docs/runtime.md "Checkpoint and resume"): every
// --checkpoint-every T of simulated time a boundary K. Its grants stop at K − 1 and name K (StepGrant.checkpoint); the
// plant writes its state once every vehicle has flown frame K − 1, and says so; the grants then seal K
// (StepGrant.sealed) and every other service writes its own; once all have answered, checkpoints/K/complete is
// written (atomically) and the grants go on to the next boundary. A checkpoint asked for and not complete within 60 s
// stops the run naming the services that did not answer.
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "distributed.hpp"
#include "events.h"
#include "landsim/dds/topology.hpp"
#include "landsim/sim/plant_checkpoint.hpp"
#include "launch.hpp"
#include "lockstep.h"

namespace landsim::orchestrator {

class RunCheckpoints {
 public:
  RunCheckpoints(const sim::Scenario& s, const DistributedOptions& o, const landsim::dds::Topology& run);

  // Every service is started with the run folder (it writes its state there) and, resuming, the checkpoint's folder.
  void add_arguments(std::vector<Launch>& services) const;
  // The vehicles' progress as at the checkpoint resumed from (the plant's state): each its last state, or ended.
  template <class Progress>
  void resume(std::map<unsigned, Progress>& progress) const {
    if (!resumed_) return;
    for (const auto& v : resumed_->vehicles)
      if (auto it = progress.find(static_cast<unsigned>(v.vehicle)); it != progress.end()) {
        it->second.step = v.last_state_step();
        it->second.ended = v.done;
      }
  }

  void heard(const landsim::msg::Event& e);  // the services' "checkpointed" events
  long limit(long grant) const;               // no grant beyond the next boundary's step before
  bool due() const;                           // an answer moves the checkpoint on: advance()
  // Seals the boundary once the plant has answered, completes it once every service has; true when the grant changed.
  bool advance(long slowest);
  void fill(landsim::msg::StepGrant& g) const;
  std::optional<std::string> stalled() const;  // the checkpoint waited too long: why

 private:
  bool enabled() const { return every_ > 0 && next_ <= last_step_; }
  std::string out_;
  long every_;      // steps between boundaries (0: none)
  long last_step_;
  long next_;       // the next boundary K
  bool sealed_ = false;
  std::set<std::string> roles_;  // that answer
  std::map<long, std::set<std::string>> answered_;
  std::optional<sim::PlantCheckpoint> resumed_;
  std::string resume_folder_;
  std::optional<std::chrono::steady_clock::time_point> asked_;  // when the vehicles reached the boundary
};

// The last complete checkpoint of a run folder (0: none), and the run folder made ready to resume from it: the
// checkpoints after it (incomplete) removed.
long last_complete_checkpoint(const std::string& out);
void prepare_resume(const std::string& out, long boundary);

}  // namespace landsim::orchestrator
