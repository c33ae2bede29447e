// libFuzzer: the scenario loader (sim::parse_scenario, the one load_scenario uses) on any bytes. A scenario or an
// InputError (file, line, field) are the only answers; anything else escaping, a crash, a hang or a leak is a bug.
// The text is named as if in deploy/scenarios, so the seeds' `aircraft: ../aircraft/b747-100.yaml` is found.
#include <cstddef>
#include <cstdint>
#include <string>

#include "landsim/sim/input_error.hpp"
#include "landsim/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)landsim::sim::parse_scenario(text, LANDSIM_SOURCE_DIR "/deploy/scenarios/fuzz-input.yaml");
  } catch (const landsim::sim::InputError&) {
  }
  return 0;
}
