// identify_criterion (docs/specification.md §12, [A] §2): the pilot's weights k1…k7 and multipliers ν from a recorded
// capture (data: 17 numbers a sample, t, x[12], u[4]) by Rosenbrock's method — libs/optim identify_pilot_criterion.
#include "landsim/optim/capture.hpp"
#include "landsim/optim/inverse.hpp"
#include "problems.hpp"
#include "request_checks.hpp"

namespace landsim::trajopt {

Job plan_identify_criterion(const Request& q, const Models& m) {
  NamedParameters p(q);
  const IdentifyRequest checked = check_identify_criterion(p, q.data());

  return [q, checked, aircraft = m.aircraft, configuration = m.configuration](const Progress&) {
    const auto& [intervals, guess, fixed, options, record] = checked;
    optim::InverseProblem ip;
    ip.aircraft = aircraft;
    ip.configuration = configuration;
    ip.record = record;
    ip.intervals = intervals;
    try {  // the balance controls: the trim the §11 problem flies from the record's start
      ip.trim = optim::glideslope_capture(*aircraft, *configuration, record.x.front(), record.t.back(), intervals, guess)
                    .criterion.trim;
    } catch (const std::exception& e) {
      throw RequestError(std::string("data: no trim at the record's first state: ") + e.what());
    }
    const optim::Identification id = optim::identify_pilot_criterion(ip, guess, options, fixed - 1);
    Reply r = reply_to(q, "ok", id.search.status == optim::RosenbrockStatus::kMaxEvaluations ? "max_evaluations"
                                                                                             : "converged");
    const auto k = id.k.vector();
    r.controls().assign(k.data(), k.data() + k.size());
    r.controls().insert(r.controls().end(), id.nu.data(), id.nu.data() + id.nu.size());
    r.iterations(id.search.evaluations);
    r.cost(id.objective);
    add_results(r, {{"objective0", id.objective0}, {"stages", static_cast<double>(id.search.stages)}});
    for (int i = 0; i < 7; ++i) add_results(r, {{"k" + std::to_string(i + 1), k[i]}});
    return r;
  };
}

}  // namespace landsim::trajopt
