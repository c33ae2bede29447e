#include "desired_trajectory_client.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "client.hpp"
#include "desired_trajectory_reply.hpp"

namespace landsim::trajopt {

namespace {

std::string what_of(int vehicle) { return "desired trajectory of vehicle " + std::to_string(vehicle); }

}  // namespace

PendingTrajectory send_desired_trajectory_request(OptimizationClient& client, int vehicle,
                                                  const Eigen::Vector3d& nominal_wind, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  if (!client.connect(timeout))
    throw std::runtime_error(what_of(vehicle) + ": no landsim-trajopt answers on domain " +
                             std::to_string(client.domain()) + " within " + std::to_string(timeout.count()) + " ms");
  const std::string id = client.send(make_request("desired_trajectory", {{"vehicle", vehicle},
                                                                         {"nominal_wind_x", nominal_wind.x()},
                                                                         {"nominal_wind_y", nominal_wind.y()},
                                                                         {"nominal_wind_z", nominal_wind.z()}}));
  return {vehicle, id, deadline};
}

DesiredTrajectory await_desired_trajectory(OptimizationClient& client, const PendingTrajectory& sent) {
  const auto left = std::max(std::chrono::milliseconds(0), std::chrono::duration_cast<std::chrono::milliseconds>(
                                                               sent.deadline - std::chrono::steady_clock::now()));
  Reply r;
  try {
    r = client.await(sent.id, left);
  } catch (const std::runtime_error& e) {  // no reply in time, or a signal
    throw std::runtime_error(what_of(sent.vehicle) + ": " + e.what());
  }
  if (r.status() != "ok")
    throw std::runtime_error(what_of(sent.vehicle) + ": landsim-trajopt refused: " + r.message().to_string());
  return desired_trajectory_of(r);
}

DesiredTrajectory request_desired_trajectory(OptimizationClient& client, int vehicle, const Eigen::Vector3d& nominal_wind,
                                             std::chrono::milliseconds timeout) {
  return await_desired_trajectory(client, send_desired_trajectory_request(client, vehicle, nominal_wind, timeout));
}

DesiredTrajectory request_desired_trajectory(landsim::dds::Participant& participant, int vehicle,
                                             const Eigen::Vector3d& nominal_wind, std::chrono::milliseconds timeout) {
  OptimizationClient client(participant, requester_name(participant));
  return request_desired_trajectory(client, vehicle, nominal_wind, timeout);
}

pilot::RegulatorPlan request_regulator_plan(OptimizationClient& client, int vehicle, const State& x, double t,
                                           std::chrono::milliseconds timeout) {
  const std::string what = "the regulator plan of vehicle " + std::to_string(vehicle) + "'s pilot";
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  if (!client.connect(timeout))
    throw std::runtime_error(what + ": no landsim-trajopt answers on domain " + std::to_string(client.domain()));
  std::vector<std::pair<std::string, double>> params{{"vehicle", vehicle}, {"t", t}};
  for (int i = 0; i < kStateSize; ++i) params.emplace_back(std::string(kStateNames[i]), x[i]);
  const std::string id = client.send(make_request("pilot_regulator", params));
  Reply r;
  try {
    r = client.await(id, std::max(std::chrono::milliseconds(0), std::chrono::duration_cast<std::chrono::milliseconds>(
                                                                   deadline - std::chrono::steady_clock::now())));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(what + ": " + e.what());
  }
  if (r.status() != "ok") throw std::runtime_error(what + ": landsim-trajopt refused: " + r.message().to_string());
  return regulator_plan_of(r);
}

std::string requester_name(const landsim::dds::Participant& participant) {
  // A requester name of its own per client: request ids stay unique among the processes and clients of a run.
  static std::atomic<int> clients{0};
  return participant.name().substr(0, 24) + "-" + std::to_string(getpid()) + "-" + std::to_string(clients++);
}

}  // namespace landsim::trajopt
