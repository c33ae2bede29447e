#pragma once
// `landsim topics --domain N [--wait S]` (issue 16, docs/topic-contract.md "Watching a run"): the topics of a live
// run with their types, and who writes and reads each — what `ros2 topic list -v` users expect. It listens to
// discovery for S seconds (2 by default) from a participant without a role, which takes no place in the run.
#include <CLI/CLI.hpp>

namespace landsim::orchestrator {

struct TopicsOptions {
  int domain = -1;
  double wait = 2.0;  // s of discovery before the listing
};

CLI::App* add_topics_command(CLI::App& app, TopicsOptions& o);
// Prints one block per topic on stdout; 0.
int topics(const TopicsOptions& o);

}  // namespace landsim::orchestrator
