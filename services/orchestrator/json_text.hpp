#pragma once
// Values of summary.json written so that the file is always valid JSON (RFC 8259), whatever a scenario's names or
// a vehicle's end hold: docs/runtime.md "The run folder".
#include <string>

namespace landsim::orchestrator {

// A JSON string literal, quotes included: `"` and `\` escaped, control characters as \n, \t… or \u00XX, and each byte
// that is not part of a well-formed UTF-8 sequence replaced by U+FFFD (the text is for reading, not a round trip).
std::string json_string(const std::string& text);
// A JSON number with 10 significant digits; null for NaN or an infinity (JSON has no such numbers).
std::string json_number(double value);

}  // namespace landsim::orchestrator
