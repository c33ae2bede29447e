#pragma once
// The distributed runtime as a module that `landsim` loads on its first distributed command (issue 14): the
// in-process commands (`run --in-process`, `validate`, `campaign`, the reports) never map Fast DDS and OpenSSL,
// whose loading — some 560 page faults of ~35 µs each on these machines — was a quarter of a 150 s in-process run
// (docs/performance.md "In one process"). The module is build/bin/landsim-runtime.so, beside the executable.
#include "capacity_check.hpp"
#include "distributed.hpp"
#include "echo_command.hpp"
#include "topics_command.hpp"
#include "host_command.hpp"
#include "optimize_command.hpp"
#include "replay_command.hpp"
#include "resume_command.hpp"
#include "security_command.hpp"

namespace landsim::orchestrator {

// What the module does for `landsim` (each as the function of the same name in its header).
struct RuntimeModule {
  void (*check_capacity)(const sim::Scenario& s, const DistributedOptions& o);
  int (*run_distributed)(const sim::Scenario& s, const DistributedOptions& o);
  int (*resume)(const ResumeOptions& o);
  int (*optimize)(const OptimizeOptions& o);
  int (*security_permissions)(const SecurityPermissionsOptions& o);
  int (*host)(const HostOptions& o);
  int (*echo)(const EchoOptions& o);
  int (*topics)(const TopicsOptions& o);
  int (*replay)(const ReplayOptions& o);
};

// The module, loaded once; throws std::runtime_error naming the file and the loader's reason when it cannot be.
const RuntimeModule& runtime();

}  // namespace landsim::orchestrator

// The module's one entry point (runtime_entry.cpp).
extern "C" const landsim::orchestrator::RuntimeModule* landsim_runtime_module();
