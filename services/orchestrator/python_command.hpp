#pragma once
// Debian's Python for what landsim draws (docs/python.md): /usr/bin/python3 with libs/python on PYTHONPATH, as a
// child process whose exit status is returned (127: it could not start).
#include <string>
#include <vector>

namespace landsim::orchestrator {

int run_python(const std::vector<std::string>& args);

}  // namespace landsim::orchestrator
