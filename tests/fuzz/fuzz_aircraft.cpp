// libFuzzer: the aircraft loader (sim::parse_aircraft, the one load_aircraft uses) on any bytes. An aircraft or an
// InputError (file, line, field) are the only answers; anything else escaping, a crash, a hang or a leak is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "landsim/sim/aircraft_file.hpp"
#include "landsim/sim/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)landsim::sim::parse_aircraft(text, "fuzz-input.yaml");
  } catch (const landsim::sim::InputError&) {
  }
  return 0;
}
