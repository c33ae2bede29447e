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
  const auto& [height, touchdown_sink_rate, thrust] = d.flare;  // every field of FlareLaw: a new one fails here
  add_results(r, {{"flare_height", height},
                  {"flare_thrust", 1.0 + static_cast<int>(thrust)},
                  {"touchdown_sink_rate", touchdown_sink_rate},
                  {"capture", d.capture ? 1.0 : 0.0}});
  if (!d.capture) return;
  const auto& [x, path_height, slope] = *d.capture;  // every field of CapturePath
  r.x(x);
  r.y(path_height);
  r.controls(slope);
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
  if (capture == 0) return d;
  if (r.x().size() < 2 || r.y().size() != r.x().size() || r.controls().size() != r.x().size())
    throw malformed(r, "the capture path's x, y, controls have " + std::to_string(r.x().size()) + ", " +
                           std::to_string(r.y().size()) + ", " + std::to_string(r.controls().size()) +
                           " samples (equal, at least 2)");
  d.capture = control::CapturePath{r.x(), r.y(), r.controls()};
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
