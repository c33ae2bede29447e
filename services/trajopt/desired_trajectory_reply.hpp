#pragma once
// The desired_trajectory reply (docs/trajopt.md): the flare law as named results, the capture path in the trajectory
// and controls sequences; and the pilot_regulator reply (issue 17): the plan's start, tf, node count and status as
// results, its node values in controls. Written by landsim-trajopt, read by the requesters; doubles travel exactly in CDR, so what
// is read equals what was written bit for bit (the autoland flying it flies the library's trajectory).
#include "landsim/control/desired_trajectory.hpp"
#include "landsim/pilot/regulator_plan.hpp"
#include "reply.hpp"

namespace landsim::trajopt {

// Adds d to r: results flare_height, flare_thrust (1…4: R1…R4), touchdown_sink_rate, capture (0/1); with a capture,
// x = its Xg, y = its height, controls = its slope.
void put_desired_trajectory(Reply& r, const control::DesiredTrajectory& d);

// The desired trajectory of an "ok" reply. Throws std::runtime_error naming the request and the field when a result
// is missing or out of its range, or the path's sequences are of unequal length or shorter than 2 samples.
control::DesiredTrajectory desired_trajectory_of(const Reply& r);

// Adds p to r: results start, tf (s), nodes, converged (0/1); controls = the node values, 4 a node.
void put_regulator_plan(Reply& r, const pilot::RegulatorPlan& p);
// The plan of an "ok" reply; throws std::runtime_error naming the request and the field as desired_trajectory_of.
pilot::RegulatorPlan regulator_plan_of(const Reply& r);

}  // namespace landsim::trajopt
