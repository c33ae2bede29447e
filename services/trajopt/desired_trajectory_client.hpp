#pragma once
// A run's service asks landsim-trajopt for a vehicle's desired trajectory (docs/specification.md §13; issue 11: solved
// once per run, by trajopt, before the first step is granted), on the service's own participant (docs/trajopt.md,
// "desired_trajectory"), or for its pilot's regulator plan at a takeover ("pilot_regulator"). The answer is
// sim::desired_trajectory's for that vehicle in that nominal air, bit for bit.
#include <Eigen/Core>

#include <chrono>
#include <string>

#include "landsim/control/desired_trajectory.hpp"
#include "landsim/pilot/regulator_plan.hpp"
#include "client.hpp"
#include "landsim/dds/participant.hpp"

namespace landsim::trajopt {

using control::DesiredTrajectory;

// Pings until a trajopt answers on the participant's domain, sends desired_trajectory {vehicle, nominal_wind_x/y/z}
// and returns the reply's flare law and capture path (none on the deck). `nominal_wind` is the air of the vehicle's
// nominal landing in its landing's axes, m/s: zero on a runway; over the deck the still air as it moves over it.
// `timeout` bounds the whole call (a runway capture takes ≈ 5 s of the service's CPU). Throws std::runtime_error
// naming the vehicle and the cause: no trajopt answering, no reply in time (or a signal), the service's error
// message, a malformed reply.
DesiredTrajectory request_desired_trajectory(OptimizationClient& client, int vehicle, const Eigen::Vector3d& nominal_wind,
                                             std::chrono::milliseconds timeout);
// The same in two halves, so that a service asks for several vehicles at once and trajopt's workers solve them side
// by side (issue 14: `make demo`'s two were solved one after the other, 2.4 s of its start-up): the request sent
// (its deadline `timeout` from now), then its answer awaited.
struct PendingTrajectory {
  int vehicle;
  std::string id;
  std::chrono::steady_clock::time_point deadline;
};
PendingTrajectory send_desired_trajectory_request(OptimizationClient& client, int vehicle,
                                                  const Eigen::Vector3d& nominal_wind, std::chrono::milliseconds timeout);
DesiredTrajectory await_desired_trajectory(OptimizationClient& client, const PendingTrajectory& sent);
// The same with a client of its own on the participant, for one request.
DesiredTrajectory request_desired_trajectory(landsim::dds::Participant& participant, int vehicle,
                                             const Eigen::Vector3d& nominal_wind, std::chrono::milliseconds timeout);
// Issue 17: the §11 regulator's plan of the vehicle's pilot taking over in state x at the run's time t
// (pilot_regulator {vehicle, Vx1 … Zg, t}); sim::pilot_regulator_plan's bit for bit. Throws as
// request_desired_trajectory.
pilot::RegulatorPlan request_regulator_plan(OptimizationClient& client, int vehicle, const State& x, double t,
                                           std::chrono::milliseconds timeout);

// A requester name unique among the processes and clients of a run.
std::string requester_name(const landsim::dds::Participant& participant);

}  // namespace landsim::trajopt
