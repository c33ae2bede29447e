#pragma once
// Who flies frame k (docs/specification.md §13's takeover), decided once, by the plant, before it publishes state k:
// the decision goes out as VehicleState.engaged and a "takeover" event, and each control source reads it
// (docs/topic-contract.md). The autopilot flies until the takeover is due — at a time, below a main-gear height, or
// when the autoland has entered a mode (its mode after step k − 1, Controls(k − 1).mode) — and only while there is an
// automatic flight to take over from (the holds, or an autoland flying); from then on the pilot. A vehicle with a pilot
// and nothing automatic is his from step 0.
#include <optional>
#include <string_view>

#include "landsim/sim/scenario.hpp"

namespace landsim::sim {

enum class ControlRole { kAutopilot, kPilot };
std::string_view to_string(ControlRole r);
std::optional<ControlRole> control_role(std::string_view name);

class Arbiter {
 public:
  explicit Arbiter(const Vehicle& v);
  // mode_before: the autoland's mode after step k − 1 (none: no autoland flies, or step 0).
  ControlRole decide(double t, double gear_height, std::optional<control::AutolandMode> mode_before);
  ControlRole engaged() const { return engaged_; }
  std::optional<double> takeover_time() const { return takeover_time_; }
  bool took_over_at(double t) const { return takeover_time_ && *takeover_time_ == t; }
  // Back to a state it had (engaged() and takeover_time() of a checkpoint: docs/runtime.md "Checkpoint and resume").
  void restore(ControlRole engaged, std::optional<double> takeover_time) {
    engaged_ = engaged;
    takeover_time_ = takeover_time;
  }

 private:
  const Vehicle& v_;
  ControlRole engaged_ = ControlRole::kAutopilot;
  std::optional<double> takeover_time_;
};

std::optional<control::AutolandMode> autoland_mode(std::string_view name);  // "" → none

}  // namespace landsim::sim
