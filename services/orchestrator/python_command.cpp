#include "python_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace landsim::orchestrator {

int run_python(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const char* before = std::getenv("PYTHONPATH");
    const std::string path = std::string(LANDSIM_PYTHON_DIR) + (before && *before ? std::string(":") + before : "");
    setenv("PYTHONPATH", path.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>("python3")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv("/usr/bin/python3", argv.data());
    std::perror("landsim: cannot run /usr/bin/python3");
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace landsim::orchestrator
