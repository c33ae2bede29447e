#pragma once
// docs/specification.md §13, [A]: the anthropocentric desired trajectory — the one the modelled pilot would fly —
// handed to the autoland: glideslope tracking as he flies it (the glideslope), and the flare from his optimum flare
// height H_opt with his thrust law, in the exponential shape of [A] (an exponential from H_flare) matched to the
// touchdown sink rate of his own flare; and his glideslope capture, the §11 optimal capture with the identified
// criterion (§12), flown by the autoland as a path (docs/pilot-landing.md, "The pilot's glideslope capture").
#include <functional>

#include "landsim/control/capture_path.hpp"
#include "landsim/control/desired_trajectory.hpp"
#include "landsim/optim/gradient_method.hpp"
#include "landsim/sim/automatic_controls.hpp"
#include "landsim/sim/pilot_regulator.hpp"
#include "landsim/sim/scenario.hpp"

namespace landsim::sim {

// Called after each gradient iteration of a §11 solution (its iteration, J, |Ψ|); whatever it throws ends the solve and
// leaves the caller (landsim-trajopt's progress replies and cancellation).
using CaptureProgress = std::function<void(const optim::GradientIteration&)>;

struct PilotFlare {
  control::FlareLaw law;       // the autoland's flare: H_opt, his thrust law, his touchdown sink rate
  double touchdown_sink = 0;   // m/s, of his nominal flare
  double touchdown_past_threshold = 0;  // m
  // His flare's path (docs/specification.md §13): the main gear's height over the distance from where it came below
  // H_opt, every kFlarePathFrames frames to the touchdown, the slope dH/dXg by central differences (one-sided at the
  // ends).
  control::CapturePath path;
};

inline constexpr int kFlarePathFrames = 10;

// Flies the vehicle's pilot (his settings, the vehicle's configuration, still air) from the glideslope through his
// flare to touchdown and reads off the flare the autoland is to fly: his law and his path. Throws
// std::invalid_argument without a pilot, std::runtime_error if his flare does not end in a touchdown.
PilotFlare anthropocentric_flare(const Scenario& s, const Vehicle& v);

struct PilotCapture {
  control::CapturePath path;      // his vertical path, from the capture start to tf
  optim::CaptureProblem problem;  // the §11 problem solved (x0 the nominal capture state)
  optim::GradientResult solution;
  double lead = 0;                // m: the capture starts this far before the beam comes down to the held altitude
  double end_offset = 0;          // m: his height above the glideslope at tf
  int solves = 1;                 // §11 solutions computed to find the lead
};

// docs/specification.md §11 as the modelled pilot solves it: from x0 with the criterion the §12 inverse problem
// identifies (the seed's weights with k3 → |k3|, CriterionWeights::seed_with_load_penalty, docs/optimization.md), tf =
// 30 s, N = 10, the deviations from `ils`, the scenario's density law and model options. Throws what
// optim::glideslope_capture throws (no trim on the glide path at x0's speed and height).
optim::CaptureProblem pilot_capture_problem(const Scenario& s, const Vehicle& v, const State& x0,
                                            const nav::IlsGeometry& ils);
// Its solution by the quasi-Newton gradient method from the balance controls (300 iterations at most).
optim::GradientResult solve_pilot_capture(const optim::CaptureProblem& p, const CaptureProgress& progress = {});

// docs/specification.md §13: the §11 capture from the autoland's nominal capture state — level trim at its altitude and
// airspeed, on the localizer and the course, in still air, `lead` before the glideslope comes down to that altitude —
// with the criterion the §12 inverse problem identifies from the synthetic pilot: the seed's weights with k3 → |k3|
// (CriterionWeights::seed_with_load_penalty, docs/optimization.md). tf = 30 s, N = 10, quasi-Newton metric.
// Throws std::invalid_argument without an autoland, std::runtime_error if the gradient method does not converge.
PilotCapture pilot_capture_from(const Scenario& s, const Vehicle& v, double lead, const CaptureProgress& progress = {});

// The pilot's capture that ends on the glideslope: the lead where his §11 solution's height at tf is the
// glideslope's (|offset| ≤ 0.1 m, secant iteration from 500 m and 1000 m; docs/pilot-landing.md). Throws what
// pilot_capture_from throws, and std::runtime_error if no such lead is found in 8 solutions.
PilotCapture anthropocentric_capture(const Scenario& s, const Vehicle& v, const CaptureProgress& progress = {});

using control::DesiredTrajectory;

// What an anthropocentric vehicle's autoland flies, solved once per run (issue 11; docs/trajopt.md): the pilot's flare
// (anthropocentric_flare's law, and its path with `flare_shape: pilot_path`) and, on a runway, his capture — the
// vehicle's pilot_capture when given, else anthropocentric_capture's path; on the deck none (the capture from the
// beam). The vehicle's nominal_wind is the air of the nominal landing (deck_landing.hpp): landsim-trajopt replaces it
// by the one the requester measured. Throws std::invalid_argument when the vehicle is not `desired_trajectory:
// anthropocentric`, and what anthropocentric_flare and anthropocentric_capture throw.
DesiredTrajectory desired_trajectory(const Scenario& s, const Vehicle& v, const CaptureProgress& progress = {});

// desired_trajectory for the scenario's vehicles, as the in-process runner's solver (automatic_controls.hpp).
DesiredTrajectorySolver desired_trajectory_solver(const Scenario& s);

// Issue 17: the §11 regulator of the vehicle's pilot taking over at the run's time t in state x — pilot_capture_problem
// from x with the pilot's ILS, solved by solve_pilot_capture, flown whatever the method's status (his best plan).
// Throws std::invalid_argument without a pilot, and what pilot_capture_problem throws.
pilot::RegulatorPlan pilot_regulator_plan(const Scenario& s, const Vehicle& v, const State& x, double t);
// The library's, for a scenario that outlives it.
RegulatorSolver regulator_solver(const Scenario& s);

}  // namespace landsim::sim
