#pragma once
// SPEC §13, [A]: the anthropocentric desired trajectory — the one the modelled pilot would fly — handed to the
// autoland: glideslope tracking as he flies it (the glideslope), and the flare from his optimum flare height H_opt
// with his thrust law, in the exponential shape of [A] (an exponential from H_flare) matched to the touchdown sink
// rate of his own flare; and his glideslope capture, the §11 optimal capture with the identified criterion (§12),
// flown by the autoland as a path (docs/pilot-landing.md, "The pilot's glideslope capture").
#include "landsim/control/capture_path.hpp"
#include "landsim/optim/gradient_method.hpp"
#include "landsim/sim/automatic_controls.hpp"
#include "landsim/sim/scenario.hpp"

namespace landsim::sim {

struct PilotFlare {
  control::FlareLaw law;       // the autoland's flare: H_opt, his thrust law, his touchdown sink rate
  double touchdown_sink = 0;   // m/s, of his nominal flare
  double touchdown_past_threshold = 0;  // m
};

// Flies the vehicle's pilot (his settings, the vehicle's configuration, still air) from the glideslope through his
// flare to touchdown and reads off the flare the autoland is to fly. Throws std::invalid_argument without a pilot,
// std::runtime_error if his flare does not end in a touchdown.
PilotFlare anthropocentric_flare(const Scenario& s, const Vehicle& v);

struct PilotCapture {
  control::CapturePath path;      // his vertical path, from the capture start to tf
  optim::CaptureProblem problem;  // the §11 problem solved (x0 the nominal capture state)
  optim::GradientResult solution;
  double lead = 0;                // m: the capture starts this far before the beam comes down to the held altitude
  double end_offset = 0;          // m: his height above the glideslope at tf
  int solves = 1;                 // §11 solutions computed to find the lead
};

// SPEC §13: the §11 capture from the autoland's nominal capture state — level trim at its altitude and airspeed, on
// the localizer and the course, in still air, `lead` before the glideslope comes down to that altitude — with the
// criterion the §12 inverse problem identifies from the synthetic pilot: the seed's weights with k3 → |k3|
// (CriterionWeights::seed_with_load_penalty, docs/optimization.md). tf = 30 s, N = 10, quasi-Newton metric.
// Throws std::invalid_argument without an autoland, std::runtime_error if the gradient method does not converge.
PilotCapture pilot_capture_from(const Scenario& s, const Vehicle& v, double lead);

// The pilot's capture that ends on the glideslope: the lead where his §11 solution's height at tf is the
// glideslope's (|offset| ≤ 0.1 m, secant iteration from 500 m and 1000 m; docs/pilot-landing.md). Throws what
// pilot_capture_from throws, and std::runtime_error if no such lead is found in 8 solutions.
PilotCapture anthropocentric_capture(const Scenario& s, const Vehicle& v);

// The desired trajectory a run's anthropocentric autoland flies (automatic_controls.hpp): the flare of
// anthropocentric_flare and, on a runway, the path of anthropocentric_capture (or the vehicle's pilot_capture).
DesiredTrajectory solve_desired_trajectory(const Scenario& s, const Vehicle& v);
// The same as the in-process runner's solver for the scenario's vehicles.
DesiredTrajectorySolver desired_trajectory_solver(const Scenario& s);

}  // namespace landsim::sim
