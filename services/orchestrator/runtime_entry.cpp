// The distributed runtime module's entry point (runtime_module.hpp).
#include "runtime_module.hpp"

extern "C" const landsim::orchestrator::RuntimeModule* landsim_runtime_module() {
  using namespace landsim::orchestrator;
  static const RuntimeModule module{&check_capacity, &run_distributed, &resume, &optimize, &security_permissions, &host, &echo, &topics, &replay};
  return &module;
}
