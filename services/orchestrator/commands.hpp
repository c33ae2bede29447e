#pragma once
// `landsim`'s commands (docs/architecture.md "Commands"). A command is its options (a struct), the function that
// defines its subcommand and options on the command line (`add_X_command`), and the function that does it; `Commands`
// keeps each command's options for the parse and runs the one typed. Every command is added in commands.cpp, in the
// help's order: a new command is its own file and one line there (and, for one whose work needs DDS, its entry in
// the runtime module: runtime_module.hpp).
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace landsim::orchestrator {

class Commands {
 public:
  explicit Commands(CLI::App& app) : app_(app) {}
  // A command: `define` adds its subcommand with its options bound to an Options kept here; `run` does it once parsed.
  template <class Options>
  void add(CLI::App* (*define)(CLI::App&, Options&), std::function<int(const Options&)> run) {
    auto options = std::make_shared<Options>();
    CLI::App* command = define(app_, *options);
    commands_.push_back({command, [options, run = std::move(run)] { return run(*options); }});
  }
  // The exit code of the command typed (0 when none was).
  int run() const {
    for (const auto& [command, run] : commands_)
      if (*command) return run();
    return 0;
  }

 private:
  CLI::App& app_;
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands_;
};

// Every command of `landsim`, in the order of its help (commands.cpp).
void add_every_command(Commands& commands);

}  // namespace landsim::orchestrator
