#pragma once
// The per-step inputs of one vehicle, joined by step (docs/architecture.md "Time: lockstep"): one slot per input topic,
// so a service computes step k from the samples tagged k, never from what happened to arrive.
#include <map>
#include <tuple>

namespace landsim::dds {

template <class... T>
class StepJoin {
 public:
  template <class S>
  void put(long step, const S& sample) { slot<S>()[step] = sample; }
  template <class S>
  bool has(long step) const { return slot<S>().count(step) > 0; }
  // Whether every slot holds step `step`.
  bool complete(long step) const { return (has<T>(step) && ...); }
  template <class S>
  const S& at(long step) const { return slot<S>().at(step); }
  // Drops every slot's samples before `step`.
  void erase_before(long step) { (erase_before<T>(step), ...); }

 private:
  template <class S>
  std::map<long, S>& slot() { return std::get<std::map<long, S>>(slots_); }
  template <class S>
  const std::map<long, S>& slot() const { return std::get<std::map<long, S>>(slots_); }
  template <class S>
  void erase_before(long step) {
    auto& m = slot<S>();
    m.erase(m.begin(), m.lower_bound(step));
  }
  std::tuple<std::map<long, T>...> slots_;
};

}  // namespace landsim::dds
