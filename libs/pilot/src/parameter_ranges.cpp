#include "landsim/pilot/parameter_ranges.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace landsim::pilot {
namespace {

bool inside(double v, const Range& r) { return std::isfinite(v) && v >= r.min && v <= r.max; }

void check(double v, const Range& r, std::string_view task, std::string_view name, std::string_view unit) {
  if (inside(v, r)) return;
  std::ostringstream s;
  s << task << ": " << name << " = " << v << unit << " is outside " << r.min << "…" << r.max << unit << " (docs/specification.md §9)";
  throw std::invalid_argument(s.str());
}

}  // namespace

void validate(const CompensatoryParameters& p, const ParameterRanges& r, std::string_view task) {
  check(p.td, r.td, task, "T_D", " s");
  check(p.t1, r.t1, task, "T1", " s");
  check(p.tau, r.tau, task, "τ", " s");
  check(p.gain, r.gain, task, "K", "");
  if (!(p.gain > 0.0))
    throw std::invalid_argument(std::string(task) + ": K = " + std::to_string(p.gain) +
                                " must be > 0 (the stabilising sign, docs/pilot.md)");
}

const CompensatoryParameters& validated(const CompensatoryParameters& p, const ParameterRanges& r,
                                        std::string_view task) {
  validate(p, r, task);
  return p;
}

bool within(const CompensatoryParameters& p, const ParameterRanges& r) {
  return inside(p.td, r.td) && inside(p.t1, r.t1) && inside(p.tau, r.tau) && inside(p.gain, r.gain) && p.gain > 0.0;
}

}  // namespace landsim::pilot
