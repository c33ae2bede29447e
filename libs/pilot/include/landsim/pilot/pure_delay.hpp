#pragma once
// docs/specification.md §9 ([A] §3): the pilot's reaction delay τ, the "Δh(t − τ)" of the compensatory model, on the
// caller's fixed frame step dt. A ring buffer of past inputs; for τ not a multiple of dt the delayed value is
// interpolated linearly between the two samples that bracket t − τ (exact for multiples of dt, and for inputs linear
// over a frame).
#include <cstddef>
#include <vector>

namespace landsim::pilot {

class PureDelay {
 public:
  // τ ≥ 0 s, dt > 0 s. The line starts full of `initial`: the input is taken as steady before the first frame.
  PureDelay(double delay, double dt, double initial = 0.0);

  // Frame k: takes u(t_k), returns u(t_k − τ).
  double step(double input);
  // Forget the history: as if the input had been `value` for ever.
  void fill(double value);

  double delay() const { return delay_; }
  double dt() const { return dt_; }

 private:
  double sample(std::size_t frames_ago) const;

  double delay_;
  double dt_;
  std::size_t whole_;      // m = ⌊τ/dt⌋
  double fraction_;        // f = τ/dt − m, in [0, 1)
  std::vector<double> line_;  // the last m + 2 inputs
  std::size_t newest_ = 0;    // index of u(t_k) in line_
};

}  // namespace landsim::pilot
