// desired_trajectory (docs/specification.md §13; issue 11: solved once per run, here, before the first step is
// granted): one of the run's anthropocentric vehicles — the pilot's flare and, on a runway, his §11 glideslope capture
// — by sim::desired_trajectory, in the nominal air the requester measured (on the deck: from the ship's topic), with a
// progress reply per gradient iteration of the capture.
#include <limits>

#include "desired_trajectory_reply.hpp"
#include "landsim/sim/desired_trajectory.hpp"
#include "named_parameters.hpp"
#include "problems.hpp"

namespace landsim::trajopt {

const sim::Vehicle& vehicle_of(const sim::Scenario& s, int id) {
  std::string known;
  for (const sim::Vehicle& v : s.vehicles) {
    if (v.id == id) return v;
    known += (known.empty() ? "" : ", ") + std::to_string(v.id) + " '" + v.name + "'";
  }
  throw RequestError("parameter 'vehicle': no vehicle " + std::to_string(id) + " in " + s.file + " (" + known + ")");
}

namespace {

// The air of the nominal landing in the landing's axes (sim::nominal_air): given for a deck, still on a runway.
Eigen::Vector3d nominal_wind(NamedParameters& p, const sim::Vehicle& v) {
  Eigen::Vector3d w;
  for (int i = 0; i < 3; ++i) {
    const std::string name = std::string("nominal_wind_") + "xyz"[i];
    w[i] = v.lands_on_deck() ? p.required(name, "m/s") : p.optional(name, 0.0, "m/s");
    if (!v.lands_on_deck() && w[i] != 0)
      throw RequestError("parameter '" + name + "' (m/s): " + std::to_string(w[i]) + ", but vehicle " +
                         std::to_string(v.id) + " lands on the runway, in still air (docs/specification.md §13): 0 or none");
  }
  return w;
}

}  // namespace

Job plan_desired_trajectory(const Request& q, const Models& m) {
  if (!m.scenario)
    throw RequestError("desired_trajectory needs the run's scenario: this landsim-trajopt was started without --scenario");
  NamedParameters p(q);
  sim::Vehicle v = vehicle_of(*m.scenario, p.integer("vehicle", 1, std::numeric_limits<int>::max()));
  if (!v.anthropocentric)
    throw RequestError("parameter 'vehicle': vehicle " + std::to_string(v.id) + " '" + v.name +
                       "' flies no desired trajectory of the pilot's (its autoland is not 'desired_trajectory: "
                       "anthropocentric', docs/specification.md §13)");
  v.nominal_wind = nominal_wind(p, v);
  p.reject_unknown();

  return [q, v, scenario = m.scenario](const Progress& progress) {
    const sim::DesiredTrajectory d = sim::desired_trajectory(*scenario, v, [&](const optim::GradientIteration& it) {
      Reply r = reply_to(q, "progress");
      r.iterations(it.iteration);
      r.cost(it.cost);
      r.psi_norm(it.psi_norm);
      progress(r);
    });
    Reply r = reply_to(q, "ok", d.capture ? "flare and glideslope capture" : "flare (a deck landing: no capture)");
    put_desired_trajectory(r, d);
    return r;
  };
}

}  // namespace landsim::trajopt
