#include "desired_trajectory_reply.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace landsim::trajopt {

namespace {

std::runtime_error malformed(const Reply& r, const std::string& what, const char* kind = "desired_trajectory") {
  return std::runtime_error(std::string(kind) + " reply '" + r.request_id().to_string() + "': " + what);
}

double result(const Reply& r, const std::string& name, const char* kind = "desired_trajectory") {
  if (r.result_names().size() != r.result_values().size())
    throw malformed(r, "result_names/result_values of unequal length", kind);
  for (std::size_t i = 0; i < r.result_names().size(); ++i)
    if (r.result_names()[i].to_string() == name) return r.result_values()[i];
  throw malformed(r, "no result '" + name + "'", kind);
}

constexpr const char* kRegulator = "pilot_regulator";

}  // namespace

void put_desired_trajectory(Reply& r, const control::DesiredTrajectory& d) {
  const auto& [flare, capture, flare_path] = d;  // every field of DesiredTrajectory: a new one fails here
  const auto& [height, touchdown_sink_rate, thrust] = flare;  // every field of FlareLaw
  add_results(r, {{"flare_height", height},
                  {"flare_thrust", 1.0 + static_cast<int>(thrust)},
                  {"touchdown_sink_rate", touchdown_sink_rate},
                  {"capture", capture ? 1.0 : 0.0},
                  {"flare_path_samples", flare_path ? static_cast<double>(flare_path->x.size()) : 0.0}});
  // x, y, controls: the capture path's samples, then the flare path's (docs/trajopt.md).
  for (const auto* path : {capture ? &*capture : nullptr, flare_path ? &*flare_path : nullptr}) {
    if (!path) continue;
    const auto& [x, path_height, slope] = *path;  // every field of CapturePath
    r.x().insert(r.x().end(), x.begin(), x.end());
    r.y().insert(r.y().end(), path_height.begin(), path_height.end());
    r.controls().insert(r.controls().end(), slope.begin(), slope.end());
  }
}

control::DesiredTrajectory desired_trajectory_of(const Reply& r) {
  control::DesiredTrajectory d;
  d.flare.height = result(r, "flare_height");
  d.flare.touchdown_sink_rate = result(r, "touchdown_sink_rate");
  const double thrust = result(r, "flare_thrust");
  if (thrust != 1 && thrust != 2 && thrust != 3 && thrust != 4)
    throw malformed(r, "flare_thrust " + std::to_string(thrust) + " is none of 1…4 (R1…R4)");
  d.flare.thrust = static_cast<control::FlareThrust>(static_cast<int>(thrust) - 1);
  const double capture = result(r, "capture");
  if (capture != 0 && capture != 1) throw malformed(r, "capture " + std::to_string(capture) + " is neither 0 nor 1");
  const double flare_samples = result(r, "flare_path_samples");
  const std::size_t n = r.x().size();
  if (r.y().size() != n || r.controls().size() != n)
    throw malformed(r, "the paths' x, y, controls have " + std::to_string(n) + ", " + std::to_string(r.y().size()) +
                           ", " + std::to_string(r.controls().size()) + " samples (equal)");
  if (!(flare_samples >= 0) || flare_samples != std::floor(flare_samples) || flare_samples == 1 ||
      flare_samples > static_cast<double>(n))
    throw malformed(r, "flare_path_samples " + std::to_string(flare_samples) + " for " + std::to_string(n) +
                           " samples (0, or 2 up to the samples)");
  const std::size_t flare_n = static_cast<std::size_t>(flare_samples), capture_n = n - flare_n;
  if (capture == 1 ? capture_n < 2 : capture_n != 0)
    throw malformed(r, "the capture path has " + std::to_string(capture_n) + " samples (" +
                           (capture == 1 ? "at least 2" : "none without a capture") + ")");
  const auto part = [&](std::size_t from, std::size_t count) {
    const auto slice = [&](const std::vector<double>& v) {
      return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(from),
                                 v.begin() + static_cast<std::ptrdiff_t>(from + count));
    };
    return control::CapturePath{slice(r.x()), slice(r.y()), slice(r.controls())};
  };
  if (capture == 1) d.capture = part(0, capture_n);
  if (flare_n > 0) d.flare_path = part(capture_n, flare_n);
  return d;
}

void put_regulator_plan(Reply& r, const pilot::RegulatorPlan& p) {
  const auto& [start, tf, nodes, converged] = p;  // every field of RegulatorPlan
  add_results(r, {{"start", start}, {"tf", tf}, {"nodes", static_cast<double>(nodes.size())}, {"converged", converged ? 1.0 : 0.0}});
  for (const Controls& u : nodes) r.controls().insert(r.controls().end(), u.data(), u.data() + kControlSize);
}

pilot::RegulatorPlan regulator_plan_of(const Reply& r) {
  pilot::RegulatorPlan p;
  p.start = result(r, "start", kRegulator);
  p.tf = result(r, "tf", kRegulator);
  const double nodes = result(r, "nodes", kRegulator), converged = result(r, "converged", kRegulator);
  if (!(p.tf > 0) || !std::isfinite(p.tf) || !std::isfinite(p.start)) throw malformed(r, "tf or start out of range", kRegulator);
  if (converged != 0 && converged != 1) throw malformed(r, "converged is neither 0 nor 1", kRegulator);
  p.converged = converged == 1;
  if (!(nodes >= 2) || nodes != std::floor(nodes) || r.controls().size() != kControlSize * static_cast<std::size_t>(nodes))
    throw malformed(r, std::to_string(r.controls().size()) + " controls for " + std::to_string(nodes) + " nodes (4 a node, 2 nodes or more)",
                    kRegulator);
  for (std::size_t k = 0; k < static_cast<std::size_t>(nodes); ++k)
    p.nodes.push_back(Eigen::Map<const Controls>(r.controls().data() + kControlSize * k));
  return p;
}

}  // namespace landsim::trajopt
