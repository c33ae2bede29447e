// ship_guidance (docs/specification.md §14, [S]): the request's physical problem → guidance::min_time_program → the
// bank program in seconds and radians, its normalised durations verbatim, and the trajectory relative to the line.
#include "landsim/guidance/min_time_guidance.hpp"
#include "landsim/guidance/program_simulation.hpp"
#include "problems.hpp"
#include "request_checks.hpp"

namespace landsim::trajopt {

Reply answer_ship_guidance(const Request& q) {
  NamedParameters p(q);
  const ShipGuidanceRequest checked = check_ship_guidance(p);
  const guidance::GuidanceProblem& g = checked.problem;
  const int samples = checked.samples;

  const guidance::NormalisedProblem n = guidance::normalise(g);
  const guidance::BankProgram program = guidance::min_time_program(n);
  if (!program.found) return reply_to(q, "error", "no bank program found for this state (docs/specification.md §14)");
  const guidance::Normalisation scale = guidance::normalisation(g);
  Reply r = reply_to(q, "ok",
                     program.structure() + " " + program.region() +
                         (program.meets_along_limit ? "" : "; x_m > along_limit: the manoeuvre's parameters must change"));
  for (int i = 0; i < program.segment_count; ++i) {
    const guidance::Segment& s = program.segments[i];
    landsim::msg::ProgramSegment m;
    m.bank_sign(s.bank_sign);
    m.bank(s.bank_sign * g.bank_limit);
    m.duration(s.duration * scale.time_scale());
    m.duration_tau(s.duration);
    r.program().push_back(m);
  }
  if (samples > 0 && program.total_time > 0)
    for (const auto& s : guidance::simulate_program(n, program, program.total_time / samples)) {
      r.t().push_back(s.tau * scale.time_scale());
      r.x().push_back(s.state.x * scale.length_scale());
      r.y().push_back(0.0);
      r.z().push_back(s.state.z * scale.length_scale());
      r.heading().push_back(s.state.psi);
    }
  r.cost(program.total_time * scale.time_scale());
  add_results(r, {{"total_time", program.total_time * scale.time_scale()},
                  {"total_time_tau", program.total_time},
                  {"along_displacement", program.along_displacement * scale.length_scale()},
                  {"meets_along_limit", program.meets_along_limit ? 1.0 : 0.0},
                  {"line_heading", n.line_heading}});
  return r;
}

}  // namespace landsim::trajopt
