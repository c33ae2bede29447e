#include "named_parameters.hpp"

#include <cmath>
#include <sstream>

namespace landsim::trajopt {

namespace {
std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}  // namespace

NamedParameters::NamedParameters(const std::string& kind, const std::vector<std::string>& names,
                                 const std::vector<double>& values)
    : kind_(kind) {
  if (names.size() != values.size())
    throw RequestError("names/values: " + std::to_string(names.size()) + " names but " +
                       std::to_string(values.size()) + " values");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) throw RequestError("names[" + std::to_string(i) + "]: empty parameter name");
    if (!values_.emplace(names[i], values[i]).second)
      throw RequestError("parameter '" + names[i] + "': given twice");
  }
}

double NamedParameters::checked(const std::string& name, double v, const std::string& unit, const Range& r) const {
  const std::string field = "parameter '" + name + "'" + (unit.empty() ? "" : " (" + unit + ")");
  if (std::isnan(v)) throw RequestError(field + ": is NaN");
  if (std::isinf(v) && !r.allow_infinite) throw RequestError(field + ": is infinite");
  const bool below = r.open ? v <= r.low : v < r.low;
  const bool above = r.open ? v >= r.high : v > r.high;
  if (below || above)
    throw RequestError(field + ": " + number(v) + " is outside " + (r.open ? "(" : "[") + number(r.low) + ", " +
                       number(r.high) + (r.open ? ")" : "]"));
  return v;
}

double NamedParameters::required(const std::string& name, const std::string& unit, const Range& range) {
  const auto it = values_.find(name);
  if (it == values_.end())
    throw RequestError("parameter '" + name + "'" + (unit.empty() ? "" : " (" + unit + ")") + ": missing, " + kind_ +
                       " needs it");
  used_.insert(name);
  return checked(name, it->second, unit, range);
}

double NamedParameters::optional(const std::string& name, double fallback, const std::string& unit,
                                 const Range& range) {
  return has(name) ? required(name, unit, range) : fallback;
}

int NamedParameters::integer(const std::string& name, int low, int high) {
  const double v = required(name, "", {static_cast<double>(low), static_cast<double>(high)});
  if (v != std::floor(v)) throw RequestError("parameter '" + name + "': " + number(v) + " is not a whole number");
  return static_cast<int>(v);
}

int NamedParameters::integer(const std::string& name, int fallback, int low, int high) {
  return has(name) ? integer(name, low, high) : fallback;
}

void NamedParameters::reject_unknown() const {
  std::string unknown;
  for (const auto& [name, v] : values_)
    if (!used_.count(name)) unknown += (unknown.empty() ? "'" : ", '") + name + "'";
  if (!unknown.empty()) throw RequestError("unknown parameter " + unknown + " for " + kind_ + " (docs/trajopt.md)");
}

}  // namespace landsim::trajopt
