#pragma once
// deploy/aircraft/*.yaml → airframe::Aircraft (docs/specification.md §1). The format is in docs/aircraft-file.md.
#include <string>

#include "landsim/airframe/aircraft.hpp"

namespace landsim::sim {

// Throws InputError naming file, line and field: missing field, wrong or missing unit, NaN, negative mass or
// inertia, a duplicated key, text not UTF-8, an inertia tensor that is not positive definite, unknown key.
airframe::Aircraft load_aircraft(const std::string& file);
// The same from an aircraft file's text, named `file` in messages (load_aircraft reads the file and comes here).
airframe::Aircraft parse_aircraft(const std::string& text, const std::string& file);

}  // namespace landsim::sim
