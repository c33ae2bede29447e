#pragma once
// A control source's checkpoint (docs/runtime.md "Checkpoint and resume"): its controllers hold many nested states
// (filters, integrators, guidance, mode logic, the pilot's delays), so instead of each object's fields its state is
// its input journal — every ControlInputs it consumed, in order (sim::InputJournal) — and at boundary K the journal's
// length and each channel's next step. Restoring replays the journal through the freshly built sources (in process,
// no DDS, their controls and events dropped): the same inputs through the same deterministic code give the same state,
// bit for bit. The journal is kept only with --out (a run that checkpoints).
#include <memory>

#include "checkpoint.hpp"
#include "control_source.hpp"
#include "landsim/sim/checkpoint_file.hpp"
#include "landsim/sim/input_journal.hpp"

namespace landsim::services {

class ControlCheckpoints {
 public:
  ControlCheckpoints(landsim::dds::Service& service, std::map<unsigned, SourceChannel>& channels)
      : checkpoints_(service, true), channels_(channels) {
    if (!checkpoints_.enabled()) return;
    long keep = 0;
    if (checkpoints_.resuming()) {
      sim::CheckpointIn in(checkpoints_.state_file(checkpoints_.resume_folder()));
      in.integer("boundary");
      keep = static_cast<long>(in.integer("journal_bytes"));
      for (long long n = in.integer("channels"), i = 0; i < n; ++i) {
        const auto id = static_cast<unsigned>(in.integer("vehicle"));
        const long next = static_cast<long>(in.integer("next"));
        const bool done = in.integer("done") != 0;
        if (auto it = channels_.find(id); it != channels_.end()) it->second.next = next, it->second.done = done;
      }
      for (const sim::JournalEntry& e : sim::read_journal(checkpoints_.own_file(".journal"), keep))
        if (auto it = channels_.find(static_cast<unsigned>(e.vehicle)); it != channels_.end()) it->second.source(e.inputs);
    }
    journal_ = std::make_unique<sim::InputJournal>(checkpoints_.own_file(".journal"), keep);
  }

  void consumed(unsigned vehicle, const sim::ControlInputs& in) {
    if (journal_) journal_->append(static_cast<int>(vehicle), in);
  }

  // Service::serve, writing the checkpoints asked for once every state before the boundary is answered.
  void serve(const std::function<bool()>& ready, const std::function<bool()>& turn, bool on_arrival) {
    checkpoints_.serve(
        ready,
        [&](long boundary) {
          const sim::PlantCheckpoint& plant = checkpoints_.plant(boundary);
          for (const auto& [id, c] : channels_)
            if (const auto* v = plant.vehicle(static_cast<int>(id)); v && c.next <= v->last_answered_step()) return false;
          return true;
        },
        [&](const std::string& folder, long boundary) {
          sim::CheckpointOut out(checkpoints_.state_file(folder));
          out.integer("boundary", boundary);
          out.integer("journal_bytes", journal_->flush());
          out.integer("channels", static_cast<long long>(channels_.size()));
          for (const auto& [id, c] : channels_) {
            out.integer("vehicle", id);
            out.integer("next", c.next);
            out.integer("done", c.done);
          }
          out.commit();
        },
        turn, on_arrival);
  }

 private:
  Checkpointing checkpoints_;
  std::map<unsigned, SourceChannel>& channels_;
  std::unique_ptr<sim::InputJournal> journal_;
};

}  // namespace landsim::services
