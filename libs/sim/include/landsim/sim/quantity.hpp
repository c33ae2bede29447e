#pragma once
// Quantities at the edges (docs/specification.md §0): "85.07 m/s", "5.7 deg", "564032 lb" are converted to SI once,
// here.
#include <optional>
#include <string>
#include <string_view>

namespace landsim::sim {

enum class Dimension { kNone, kPerAngle, kAngle, kLength, kArea, kMass, kInertia, kForce, kSpeed, kTime, kAngularRate };

std::string_view dimension_name(Dimension d);
std::string_view units_of(Dimension d);  // the accepted units, for messages

// Parses "<number> [unit]". kNone and kPerAngle accept a bare number (per rad for kPerAngle); every other
// dimension needs a unit. On failure returns the reason and leaves value unset.
struct Parsed {
  std::optional<double> value;
  std::string error;
};
Parsed parse_quantity(std::string_view text, Dimension d);

// "5 m/s" → 5 and "m/s" as written, the unit not checked (a campaign keeps the unit its numbers are given in,
// docs/campaigns.md); none for a text that does not begin with a finite number.
struct NumberAndUnit {
  double number = 0;
  std::string unit;
};
std::optional<NumberAndUnit> split_quantity(std::string_view text);
// Whether `unit` is one of docs/specification.md §0's, of any dimension.
bool known_unit(std::string_view unit);

}  // namespace landsim::sim
