#pragma once
// The end of a process of this host, from the kernel (docs/topic-contract.md "Ownership and liveness"): a service started by hand on the
// orchestrator's host learns of its orchestrator's end within milliseconds, not at the end of its DDS lease (1.5 s,
// and later on a loaded machine). A Linux pidfd of the member's pid, opened only when that pid is the member — a
// `landsim` process of this host that started before the member announced itself — so that a pid of another host,
// or one reused, is never taken for it. Elsewhere the lease stays the only way.
#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include "landsim/dds/member.hpp"

namespace landsim::dds {

class ProcessWatch {
 public:
  ProcessWatch() = default;
  ~ProcessWatch();
  ProcessWatch(const ProcessWatch&) = delete;
  ProcessWatch& operator=(const ProcessWatch&) = delete;

  // Watches `m` (one member at a time; a second call is ignored) when it is a process of this host, `exe` its
  // command's name ("landsim"); `ended` runs on the watch's thread when it has ended. Whether it is watched.
  bool watch(const Member& m, const char* exe, std::function<void()> ended);

 private:
  std::optional<std::thread> thread_;
  std::atomic<bool> stop_{false};
};

// Whether the process `pid` of this host is the one a Member describes: its command's name is `exe` and it started
// before `since` (ns since the epoch; the boot time's one-second grain allowed for).
bool is_this_process(long pid, const char* exe, long long since);

}  // namespace landsim::dds
