#pragma once
// `landsim replay RUN_DIR --domain N [--rate f] [--wait S]` (issue 16, docs/recording.md): a run's recording
// (RUN_DIR/recording.db) published again on its topics, in the order recorded, paced by the source timestamps
// (`--rate 2`: twice as fast; 0: as fast as the readers take them), what `ros2 bag play` does — so that a consumer
// can be developed against a real run without running one. The samples go out with each topic's own QoS (reliable,
// keep-all), from a participant without a role: no process of a run takes them for its own.
#include <CLI/CLI.hpp>

#include <string>

namespace landsim::orchestrator {

struct ReplayOptions {
  std::string run;     // the run folder
  int domain = -1;
  double rate = 1.0;   // 0: no pacing
  double wait = 5.0;   // s: for a first reader before, and for every reader's acknowledgements after
  bool quiet = false;
};

CLI::App* add_replay_command(CLI::App& app, ReplayOptions& o);
// 0 once everything is published (and acknowledged, or --wait has passed); throws naming the file on a bad recording.
int replay(const ReplayOptions& o);

}  // namespace landsim::orchestrator
