#pragma once
// `landsim echo TOPIC --domain N [--vehicle I] [--every K] [--count C]` (issue 16, docs/topic-contract.md
// "Watching a run"): a live run's samples of one topic as JSON lines on stdout, what `ros2 topic echo` users expect.
// Its reader is best effort with a short keep-last history and its participant has no role: it never takes a place
// in the run's readiness and no reliable writer waits for it, so a consumer that stalls — stopped, or writing to a
// terminal that does not keep up — cannot slow or stall the run (a reliable one would: the writers' histories fill
// and block them). What it misses while stalled is lost to it, never to the run.
#include <CLI/CLI.hpp>

#include <string>

namespace landsim::orchestrator {

struct EchoOptions {
  std::string topic;  // "vehicle_state" or "landsim/vehicle_state"
  int domain = -1;
  int vehicle = 0;    // 0: every vehicle (topics without one: every sample)
  long every = 1;     // every K-th sample (of those of the vehicle)
  long count = 0;     // stop after this many lines (0: until SIGINT or SIGTERM)
};

CLI::App* add_echo_command(CLI::App& app, EchoOptions& o);
// 0 at the end (the count reached or a signal), 2 for a topic that is not the run's.
int echo(const EchoOptions& o);

}  // namespace landsim::orchestrator
