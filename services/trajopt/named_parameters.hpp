#pragma once
// A request's named parameters (idl/optimization.idl: names[i] = values[i], SI units), checked one by one: a bad
// request is answered with a RequestError that names the field and says why (docs/architecture.md "Behaviour under
// trouble").
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace landsim::trajopt {

// What is wrong with a request; its text goes into the error reply.
struct RequestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Bounds of one parameter (inclusive unless `open`); infinity allowed only where `allow_infinite`.
struct Range {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool open = false;
  bool allow_infinite = false;
};

class NamedParameters {
 public:
  // Throws RequestError on unequal lengths, an empty or repeated name.
  NamedParameters(const std::string& kind, const std::vector<std::string>& names, const std::vector<double>& values);
  // From a request (its bounded strings).
  template <class Request>
  explicit NamedParameters(const Request& q)
      : NamedParameters(q.kind().to_string(), strings(q.names()), q.values()) {}

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  // Throws RequestError when missing, NaN, infinite (unless allowed) or out of range; `unit` goes into messages.
  double required(const std::string& name, const std::string& unit, const Range& range = {});
  double optional(const std::string& name, double fallback, const std::string& unit, const Range& range = {});
  // A whole number within [low, high]: required, or `fallback` when not given.
  int integer(const std::string& name, int low, int high);
  int integer(const std::string& name, int fallback, int low, int high);
  // Throws RequestError naming every parameter the problem did not ask for.
  void reject_unknown() const;

 private:
  template <class Names>
  static std::vector<std::string> strings(const Names& names) {
    std::vector<std::string> out;
    for (const auto& n : names) out.push_back(n.to_string());
    return out;
  }
  double checked(const std::string& name, double v, const std::string& unit, const Range& range) const;
  std::string kind_;
  std::map<std::string, double> values_;
  std::set<std::string> used_;
};

}  // namespace landsim::trajopt
