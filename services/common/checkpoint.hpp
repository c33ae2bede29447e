#pragma once
// A service's part of checkpoint and resume (docs/runtime.md "Checkpoint and resume"). The orchestrator's grants
// name the next boundary K (StepGrant.checkpoint) and, once the plant has written its state at K, seal it
// (StepGrant.sealed): every frame before K is flown, and nothing of step K or later exists. Each service then writes
// <run>/checkpoints/K/<name>.state once it is itself at K — the plant and the ship as soon as they are, the others
// once sealed, with the plant's state saying which steps exist — and answers with a "checkpointed" event.
// With --resume <run>/checkpoints/K a service starts from its state there.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "landsim/dds/service.hpp"
#include "landsim/sim/checkpoint_file.hpp"
#include "landsim/sim/plant_checkpoint.hpp"

namespace landsim::services {

class Checkpointing {
 public:
  // needs_seal: the service can tell it is at K only once the plant's state at K is written.
  Checkpointing(landsim::dds::Service& service, bool needs_seal) : service_(service), needs_seal_(needs_seal) {
    if (resuming()) written_ = sim::read_plant_checkpoint(plant_file(resume_folder())).boundary;
  }

  // Checkpoints are written only by a service that has the run folder (--out).
  bool enabled() const { return !service_.options().out.empty(); }
  bool resuming() const { return !service_.options().resume.empty(); }
  const std::string& resume_folder() const { return service_.options().resume; }
  // This service's state file in a checkpoint folder, and the plant's (a plant started with its default name).
  std::string state_file(const std::string& folder) const { return folder + "/" + service_.options().name + ".state"; }
  static std::string plant_file(const std::string& folder) { return folder + "/plant.state"; }
  // A file of this service's that lives across checkpoints (a control source's journal).
  std::string own_file(const std::string& suffix) const {
    std::filesystem::create_directories(service_.options().out + "/checkpoints");
    return service_.options().out + "/checkpoints/" + service_.options().name + suffix;
  }
  // The plant's state at boundary K (read once a boundary).
  const sim::PlantCheckpoint& plant(long boundary) {
    if (!plant_ || plant_->boundary != boundary)
      plant_ = std::make_unique<sim::PlantCheckpoint>(
          sim::read_plant_checkpoint(plant_file(sim::checkpoint_folder(service_.options().out, boundary))));
    return *plant_;
  }

  // Service::wait, writing on the way every checkpoint the grants ask for once at_boundary(K) holds (both run with
  // the participant's lock held): write(folder, K) writes this service's state into the (existing) folder.
  bool wait(const std::function<bool()>& ready, const std::function<bool(long)>& at_boundary,
            const std::function<void(const std::string&, long)>& write) {
    while (true) {
      long due = 0;
      const bool go = service_.wait([&] { return (due = due_boundary(at_boundary)) != 0 || ready(); });
      if (!go || due == 0) return go;
      write_due(due, write);
    }
  }
  // Service::serve, the checkpoints as in wait(): a checkpoint due is a turn of its own.
  void serve(const std::function<bool()>& ready, const std::function<bool(long)>& at_boundary,
             const std::function<void(const std::string&, long)>& write, const std::function<bool()>& turn,
             bool on_arrival) {
    long due = 0;
    service_.serve([&] { return (due = due_boundary(at_boundary)) != 0 || ready(); },
                   [&] {
                     if (due == 0) return turn();
                     write_due(due, write);
                     return true;
                   },
                   on_arrival);
  }

 private:
  // The boundary K the grants ask for and this service is at (0: none); with the lock held.
  long due_boundary(const std::function<bool(long)>& at_boundary) const {
    const long k = static_cast<long>(service_.checkpoint());
    return enabled() && k > written_ && (!needs_seal_ || service_.checkpoint_sealed()) && at_boundary(k) ? k : 0;
  }
  void write_due(long due, const std::function<void(const std::string&, long)>& write) {
    const std::string folder = sim::checkpoint_folder(service_.options().out, due);
    std::filesystem::create_directories(folder);
    write(folder, due);
    written_ = due;
    service_.checkpointed(due);
  }
  landsim::dds::Service& service_;
  bool needs_seal_;
  long written_ = 0;  // the last boundary written (or resumed from)
  std::unique_ptr<sim::PlantCheckpoint> plant_;
};

// The state file of a service with nothing to keep but the boundary (the atmosphere, the ship).
inline void write_boundary(const Checkpointing& c, const std::string& folder, long boundary) {
  sim::CheckpointOut out(c.state_file(folder));
  out.integer("boundary", boundary);
  out.commit();
}

}  // namespace landsim::services
