// pilot_regulator (issue 17; docs/trajopt.md): the §11 regulator's plan of one of the run's pilots taking over in the
// state the requester (landsim-pilot) gives, at the run's time t — sim::pilot_regulator_plan, the in-process runner's
// function, so the distributed run flies the in-process plan bit for bit.
#include <limits>
#include <string>

#include "desired_trajectory_reply.hpp"
#include "landsim/sim/desired_trajectory.hpp"
#include "named_parameters.hpp"
#include "problems.hpp"
#include "request_checks.hpp"

namespace landsim::trajopt {

Job plan_pilot_regulator(const Request& q, const Models& m) {
  if (!m.scenario)
    throw RequestError("pilot_regulator needs the run's scenario: this landsim-trajopt was started without --scenario");
  NamedParameters p(q);
  const sim::Vehicle& v = vehicle_of(*m.scenario, p.integer("vehicle", 1, std::numeric_limits<int>::max()));
  if (!v.pilot)
    throw RequestError("parameter 'vehicle': vehicle " + std::to_string(v.id) + " '" + v.name + "' has no pilot");
  State x;
  for (int i = 0; i < kStateSize; ++i) x[i] = p.required(std::string(kStateNames[i]), kStateUnits[i]);
  const double t = p.required("t", "s", {0, std::numeric_limits<double>::max()});
  p.reject_unknown();
  return [q, &v, x, t, scenario = m.scenario](const Progress&) {
    Reply r = reply_to(q, "ok", "the pilot's regulator plan");
    put_regulator_plan(r, sim::pilot_regulator_plan(*scenario, v, x, t));
    return r;
  };
}

}  // namespace landsim::trajopt
