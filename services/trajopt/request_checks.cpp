#include "request_checks.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "capture_parameters.hpp"
#include "landsim/core/units.hpp"

namespace landsim::trajopt {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2 * std::numbers::pi;

// ship_guidance's physical bounds (docs/trajopt.md): a heading within one turn either way of the line, γ0 up to 80°
// (tan γ0 ≤ 5.7; at π/2 the turn rate is infinite and the search endless), offsets within 100 km, speeds below
// Mach 1 at sea level, a gravity between the Moon's and twice Jupiter's.
constexpr double kMaxBank = 80 * units::kDeg;
constexpr double kMaxOffset = 100e3;  // m
constexpr double kMaxSpeed = 340;     // m/s
constexpr Range kOffset{-kMaxOffset, kMaxOffset};
constexpr Range kVelocity{-kMaxSpeed, kMaxSpeed};

// [A] Table 1, point H1 (docs/specification.md §11; the same start as docs/optimization.md's figures).
State h1() {
  State x;
  x << 107.0, -12.38, -1.923, -1.342e-2, -1.992e-2, -1.812e-3, 4.847e-2, -5.855e-2, 2.035e-2, -1.208e4, 862.2, 551.8;
  return x;
}

constexpr std::size_t kSampleSize = 1 + kStateSize + kControlSize;

optim::PilotRecord record_of(const std::vector<double>& d) {
  if (d.size() % kSampleSize != 0 || d.size() / kSampleSize < 3)
    throw RequestError("data: " + std::to_string(d.size()) + " numbers; the record needs 17 a sample (t, x[12], u[4]) "
                       "and at least 3 samples");
  optim::PilotRecord rec;
  for (std::size_t i = 0; i < d.size(); i += kSampleSize) {
    for (std::size_t j = 0; j < kSampleSize; ++j)
      if (!std::isfinite(d[i + j]))
        throw RequestError("data: sample " + std::to_string(i / kSampleSize) + ", column " + std::to_string(j) +
                           " is not finite");
    rec.t.push_back(d[i]);
    rec.x.push_back(Eigen::Map<const State>(&d[i + 1]));
    rec.u.push_back(Eigen::Map<const Controls>(&d[i + 1 + kStateSize]));
  }
  if (rec.t.front() != 0.0) throw RequestError("data: the record must start at t = 0");
  for (std::size_t i = 1; i < rec.t.size(); ++i)
    if (!(rec.t[i] > rec.t[i - 1])) throw RequestError("data: t not increasing at sample " + std::to_string(i));
  return rec;
}

}  // namespace

ShipGuidanceRequest check_ship_guidance(NamedParameters& p) {
  ShipGuidanceRequest r;
  guidance::GuidanceProblem& g = r.problem;
  g.lateral_offset = p.required("z0", "m", kOffset);
  g.heading = p.required("psi0", "rad", {-kTwoPi, kTwoPi});
  g.along_offset = p.optional("x0", 0.0, "m", kOffset);
  g.airspeed = p.required("airspeed", "m/s", {10, kMaxSpeed});
  g.bank_limit = p.required("bank_limit", "rad", {0, kMaxBank, true});
  g.on_line.ship_along = p.optional("ship_along", 0.0, "m/s", kVelocity);
  g.on_line.ship_across = p.optional("ship_across", 0.0, "m/s", kVelocity);
  g.on_line.wind_along = p.optional("wind_along", 0.0, "m/s", kVelocity);
  g.on_line.wind_across = p.optional("wind_across", 0.0, "m/s", kVelocity);
  g.along_limit = p.optional("along_limit", kInf, "m", {0, kInf, true, true});
  g.gravity = p.optional("gravity", kGravity, "m/s^2", {1, 30});
  // [S] (3): the line can be held only if the crosswind relative to the ship is below the airspeed.
  const double cross = g.on_line.wind_across - g.on_line.ship_across;
  if (!(std::abs(cross) < g.airspeed))
    throw RequestError("parameters 'wind_across' - 'ship_across' (m/s): |" + std::to_string(cross) +
                       "| is not below 'airspeed' " + std::to_string(g.airspeed) + ": the line cannot be held (docs/specification.md §14)");
  r.samples = p.integer("samples", 50, 0, 100000);
  p.reject_unknown();
  return r;
}

CaptureRequest check_glideslope_capture(NamedParameters& p) {
  CaptureRequest r;
  r.x0 = h1();
  for (int i = 0; i < kStateSize; ++i) r.x0[i] = p.optional(std::string(kStateNames[i]), r.x0[i], kStateUnits[i]);
  r.tf = p.optional("tf", 30.0, "s", {0, 600, true});
  r.intervals = p.integer("intervals", 10, 1, 200);
  r.k = criterion_weights(p, optim::CriterionWeights::seed_with_load_penalty());
  r.options.metric_update = p.integer("quasi_newton", 1, 0, 1) ? optim::Metric::kQuasiNewton : optim::Metric::kFixed;
  r.options.max_iterations = p.integer("max_iterations", 300, 0, 100000);
  r.samples = p.integer("samples", 100, 0, 100000);
  for (int j = 0; j < kControlSize; ++j) {  // each control's node values within [<name>_min, <name>_max]
    const std::string name(kControlNames[j]), unit = j == kThrottle ? "" : "rad";
    r.bounds.lower[j] = p.optional(name + "_min", r.bounds.lower[j], unit);
    r.bounds.upper[j] = p.optional(name + "_max", r.bounds.upper[j], unit);
    if (!(r.bounds.lower[j] <= r.bounds.upper[j]))
      throw RequestError("parameters '" + name + "_min', '" + name + "_max': the lower bound is above the upper");
  }
  r.bounds.free_terminal_time = p.integer("free_tf", 0, 0, 1) == 1;
  r.bounds.tf_min = p.optional("tf_min", 1.0, "s", {0, 600, true});
  r.bounds.tf_max = p.optional("tf_max", 600.0, "s", {0, 600});
  if (r.bounds.free_terminal_time && !(r.bounds.tf_min <= r.tf && r.tf <= r.bounds.tf_max))
    throw RequestError("parameters 'tf_min', 'tf', 'tf_max': need tf_min ≤ tf ≤ tf_max (tf is the free tf's start)");
  p.reject_unknown();
  return r;
}

IdentifyRequest check_identify_criterion(NamedParameters& p, const std::vector<double>& data) {
  IdentifyRequest r;
  r.intervals = p.integer("intervals", 10, 1, 200);
  r.guess = criterion_weights(p, optim::CriterionWeights::seed_with_load_penalty());
  r.fixed = p.integer("fixed", 4, 1, 7);  // the weight that keeps its guess: the scale (k4 = 1, [A])
  r.options.max_evaluations = p.integer("max_evaluations", 20000, 1, 10000000);
  p.reject_unknown();
  r.record = record_of(data);
  return r;
}

}  // namespace landsim::trajopt
