#pragma once
// `landsim optimize KIND --param name=value … [--params-file FILE.yaml] [--scenario FILE] [--domain N] [--attach]`: one request to
// landsim-trajopt from the shell (docs/architecture.md "Commands"; docs/trajopt.md). Without a trajopt answering on the
// domain the command starts one for itself (and stops it at the end), unless --attach requires one.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace landsim::orchestrator {

struct OptimizeOptions {
  std::string kind;                 // ship_guidance | glideslope_capture | identify_criterion | desired_trajectory
  std::vector<std::string> params;  // "name=value", SI units
  std::string params_file;          // YAML map name: value (read first; --param overrides)
  std::string record;               // identify_criterion: CSV, 17 columns t, x[12], u[4]
  std::string scenario;             // the scenario of a trajopt started here (desired_trajectory's vehicles)
  int domain = -1;                  // −1: a free one, with a trajopt of our own
  bool attach = false;              // require a trajopt already answering on --domain
  double connect_timeout = 5.0;     // s: how long to look for a trajopt (discovery takes up to ~2 s here)
  double timeout = 600.0;           // s: for the final reply
  std::string trajectory_csv;       // write the reply's trajectory here
  bool quiet = false;               // no progress lines
};

CLI::App* add_optimize_command(CLI::App& app, OptimizeOptions& o);
// 0: ok; 2: bad command line; 3: the service's error reply (its message on stderr); 4: no service or no reply.
int optimize(const OptimizeOptions& o);

}  // namespace landsim::orchestrator
