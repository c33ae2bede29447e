// landsim: the command a user types (docs/architecture.md "Commands"): `run` (distributed over DDS by default, or
// --in-process), `campaign`, `validate`, `trim`, `optimize` (one trajopt request), … — every one in commands.cpp.
#include <CLI/CLI.hpp>
#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "landsim/sim/input_error.hpp"
#include "landsim_commit.h"
#include "usage_error.hpp"

int main(int argc, char** argv) {
  using namespace landsim;
  CLI::App app{"landsim: approach and landing simulation (docs/specification.md, docs/architecture.md)"};
  app.require_subcommand(1);
  app.fallthrough();  // --log-level also after the command's own options
  app.set_version_flag("--version", "landsim " LANDSIM_VERSION " (" LANDSIM_COMMIT ")");
  // Results on stdout, logs (progress, warnings) on stderr; SPDLOG_LEVEL or --log-level, which the services inherit.
  spdlog::set_default_logger(spdlog::stderr_color_st("landsim"));
  spdlog::cfg::load_env_levels();
  std::string log_level;
  app.add_option("--log-level", log_level, "what is logged: trace, debug, info (default), warn, error, off; also "
                                           "SPDLOG_LEVEL; the services started inherit it")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  orchestrator::Commands commands(app);
  orchestrator::add_every_command(commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the message (or the help, or the version)
    return code == 0 ? 0 : 2;      // a bad command line is bad input
  }
  if (!log_level.empty()) {
    spdlog::set_level(spdlog::level::from_str(log_level));
    setenv("SPDLOG_LEVEL", log_level.c_str(), 1);
  }
  try {
    return commands.run();
  } catch (const std::exception& e) {
    std::cerr << "landsim: " << e.what() << "\n";
    // Bad input (a file, a command line) is 2, anything else 1.
    const bool bad_input = dynamic_cast<const sim::InputError*>(&e) || dynamic_cast<const orchestrator::UsageError*>(&e);
    return bad_input ? 2 : 1;
  }
}
