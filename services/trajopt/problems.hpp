#pragma once
// What landsim-trajopt answers (docs/trajopt.md): one function per request kind, from the request's named
// parameters to the libraries' problem and back to a reply. A bad request throws RequestError (named_parameters.hpp).
#include <functional>

#include "landsim/airframe/aircraft.hpp"
#include "reply.hpp"

namespace landsim::sim {
struct Scenario;
struct Vehicle;
}

namespace landsim::trajopt {

// docs/specification.md §14: the minimum-time bank program onto the ship's moving line — microseconds, answered at
// once.
Reply answer_ship_guidance(const Request& q);

// A long problem, checked on the receiving loop and solved later on a worker; `progress` publishes a progress reply
// (and throws to cancel when the service stops).
using Progress = std::function<void(Reply&)>;
using Job = std::function<Reply(const Progress& progress)>;

// The aircraft the long problems fly (the service's --aircraft and --configuration), and the run's scenario
// (--scenario; none without it).
struct Models {
  const airframe::Aircraft* aircraft = nullptr;
  const airframe::Configuration* configuration = nullptr;
  const sim::Scenario* scenario = nullptr;
};

// docs/specification.md §11: the glideslope capture by the gradient method (libs/optim minimize_capture) — seconds.
Job plan_glideslope_capture(const Request& q, const Models& m);
// docs/specification.md §12: the pilot's criterion identified from a recorded capture (libs/optim
// identify_pilot_criterion).
Job plan_identify_criterion(const Request& q, const Models& m);
// docs/specification.md §13: the anthropocentric desired trajectory of one of the scenario's vehicles (libs/sim
// desired_trajectory), in the nominal air the requester gives — seconds (a runway capture: three §11 solutions).
Job plan_desired_trajectory(const Request& q, const Models& m);
// Issue 17: the §11 regulator's plan of a vehicle's pilot taking over in the state given (libs/sim
// pilot_regulator_plan) — a fraction of a second: one §11 solution.
Job plan_pilot_regulator(const Request& q, const Models& m);
// The scenario's vehicle `id`; RequestError naming the scenario's vehicles when it has none of that id.
const sim::Vehicle& vehicle_of(const sim::Scenario& s, int id);

}  // namespace landsim::trajopt
