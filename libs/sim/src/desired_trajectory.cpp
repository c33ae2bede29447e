#include "landsim/sim/desired_trajectory.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "landsim/airframe/trim.hpp"

#include "landsim/sim/flare_trial.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

PilotFlare anthropocentric_flare(const Scenario& s, const Vehicle& v) {
  if (!v.pilot) throw std::invalid_argument(v.name + ": the anthropocentric trajectory needs the vehicle's 'pilot'");
  FlareTrialSetup setup = nominal_landing(s, v, s.tolerances);
  setup.scenario.output_every = 1;  // every frame to the path's sampling
  const auto& law = v.pilot->flare_law;
  std::vector<Sample> flare;  // from the first frame below his flare height to the touchdown
  Sample last;
  long frame = 0;
  const pilot::FlareTrial t = fly_flare_trial(setup, law.height, law.thrust, v.pilot->flare.gain, [&](const Sample& x) {
    if ((!flare.empty() || x.gear_height < law.height) && frame++ % kFlarePathFrames == 0) flare.push_back(x);
    last = x;
  });
  if (!flare.empty() && last.x[kXg] > flare.back().x[kXg]) flare.push_back(last);  // the touchdown frame
  if (!t.touched_down)
    throw std::runtime_error(v.name + ": the pilot's own flare from " + std::to_string(law.height) +
                             " m does not end in a touchdown");
  PilotFlare f;
  f.law = law;
  f.law.touchdown_sink_rate = t.sink_rate;
  f.touchdown_sink = t.sink_rate;
  f.touchdown_past_threshold = t.past_threshold;
  if (flare.size() < 3) throw std::runtime_error(v.name + ": the pilot's own flare is too short to follow");
  control::CapturePath& p = f.path;
  for (const Sample& x : flare) {
    p.x.push_back(x.x[kXg] - flare.front().x[kXg]);
    p.height.push_back(x.gear_height);
  }
  const std::size_t n = p.x.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    p.slope.push_back((p.height[b] - p.height[a]) / (p.x[b] - p.x[a]));
  }
  return f;
}

optim::CaptureProblem pilot_capture_problem(const Scenario& s, const Vehicle& v, const State& x0,
                                            const nav::IlsGeometry& ils) {
  optim::CaptureProblem p = optim::glideslope_capture(s.aircraft, s.config(v), x0, 30.0, 10,
                                                      optim::CriterionWeights::seed_with_load_penalty(),
                                                      s.atmosphere.density_model, ils);  // trimmed on the beam as received
  p.model = s.model;
  return p;
}

optim::GradientResult solve_pilot_capture(const optim::CaptureProblem& p, const CaptureProgress& progress) {
  optim::GradientOptions o;
  o.metric_update = optim::Metric::kQuasiNewton;
  o.max_iterations = 300;
  o.on_iteration = progress;
  return optim::minimize_capture(p, p.constant(p.criterion.trim), o);
}

PilotCapture pilot_capture_from(const Scenario& s, const Vehicle& v, double lead, const CaptureProgress& progress) {
  if (!v.autoland) throw std::invalid_argument(v.name + ": the pilot's glideslope capture needs the vehicle's 'autoland'");
  const control::AutolandSettings& a = *v.autoland;
  const auto& aircraft = s.aircraft;
  const auto& configuration = s.config(v);
  // The nominal capture state: level at the held altitude, on the localizer, `lead` before the beam comes down to it.
  airframe::TrimRequest level;
  level.airspeed = a.approach_speed;
  level.height = a.altitude;
  level.x = a.ils.glideslope_x - a.altitude / std::tan(nav::received_glideslope_angle(a.ils)) - lead;
  level.environment.density = s.atmosphere.density_model;
  PilotCapture c;
  c.lead = lead;
  // docs/specification.md §11 with the identified criterion, the deviations measured from the autoland's own ILS.
  c.problem = pilot_capture_problem(s, v, airframe::trim(aircraft, configuration, level, s.model).x, a.ils);
  c.solution = solve_pilot_capture(c.problem, progress);
  if (c.solution.status != optim::GradientStatus::kConverged)
    throw std::runtime_error(v.name + ": the pilot's glideslope capture (docs/specification.md §11) did not converge in " +
                             std::to_string(c.solution.history.size() - 1) + " iterations");
  // His path, sampled every 0.1 s: height and slope Ẏg/Ẋg of the centre of mass over Xg.
  for (const auto& p : optim::simulate_capture(c.problem, c.solution.theta, 300)) {
    const State xdot = airframe::derivative<double>(p.x, p.u, c.problem.environment, aircraft, configuration, s.model);
    c.path.x.push_back(p.x[kXg]);
    c.path.height.push_back(p.x[kYg]);
    c.path.slope.push_back(xdot[kYg] / xdot[kXg]);
  }
  c.end_offset = c.path.height.back() - nav::received_glideslope_height(c.path.end(), a.ils);  // the beam he joins
  return c;
}

PilotCapture anthropocentric_capture(const Scenario& s, const Vehicle& v, const CaptureProgress& progress) {
  // The path's shape hardly depends on where it starts (the terminal cost is light, docs/pilot-landing.md), so the
  // offset at tf falls almost linearly with the lead (by ≈ tan θгл): a secant iteration on it.
  PilotCapture before = pilot_capture_from(s, v, 500.0, progress);
  PilotCapture c = pilot_capture_from(s, v, 1000.0, progress);
  int solves = 2;
  while (std::abs(c.end_offset) > 0.1) {
    if (solves == 8 || c.end_offset == before.end_offset)
      throw std::runtime_error(v.name + ": no capture start found from which the pilot's capture ends on the glideslope");
    const double lead = c.lead - c.end_offset * (c.lead - before.lead) / (c.end_offset - before.end_offset);
    before = std::move(c);
    c = pilot_capture_from(s, v, lead, progress);
    ++solves;
  }
  c.solves = solves;
  return c;
}

DesiredTrajectory desired_trajectory(const Scenario& s, const Vehicle& v, const CaptureProgress& progress) {
  if (!v.anthropocentric)
    throw std::invalid_argument(v.name + ": its autoland flies no desired trajectory of the pilot's (not "
                                "'desired_trajectory: anthropocentric', docs/specification.md §13)");
  DesiredTrajectory d;
  const PilotFlare flare = anthropocentric_flare(s, v);
  d.flare = flare.law;
  if (v.pilot_flare_path) d.flare_path = flare.path;
  if (!v.lands_on_deck()) d.capture = v.pilot_capture ? *v.pilot_capture : anthropocentric_capture(s, v, progress).path;
  return d;
}

DesiredTrajectorySolver desired_trajectory_solver(const Scenario& s) {
  return [&s](const Vehicle& v) { return desired_trajectory(s, v); };
}

pilot::RegulatorPlan pilot_regulator_plan(const Scenario& s, const Vehicle& v, const State& x, double t) {
  if (!v.pilot) throw std::invalid_argument(v.name + ": the §11 regulator is the vehicle's pilot's, and it has none");
  const optim::CaptureProblem p = pilot_capture_problem(s, v, x, v.pilot->ils);
  const optim::GradientResult r = solve_pilot_capture(p);
  pilot::RegulatorPlan plan{t, p.grid.tf, {}, r.status == optim::GradientStatus::kConverged};
  for (int k = 0; k < p.grid.nodes(); ++k) plan.nodes.push_back(r.theta.segment<kControlSize>(kControlSize * k));
  return plan;
}

RegulatorSolver regulator_solver(const Scenario& s) {
  return [&s](const Vehicle& v, const State& x, double t) { return pilot_regulator_plan(s, v, x, t); };
}

}  // namespace landsim::sim
