// glideslope_capture (docs/specification.md §11, [A] §2): from x0 (default [A] Table 1 point H1) fly the criterion's
// optimal controls on a ControlGrid for tf — libs/optim glideslope_capture + minimize_capture, a progress reply per
// gradient iteration (J, |Ψ|), then θ and the trajectory.
#include <array>

#include "landsim/nav/ils.hpp"
#include "landsim/optim/gradient_method.hpp"
#include "problems.hpp"
#include "request_checks.hpp"

namespace landsim::trajopt {

Job plan_glideslope_capture(const Request& q, const Models& m) {
  NamedParameters p(q);
  const CaptureRequest checked = check_glideslope_capture(p);

  return [q, checked, aircraft = m.aircraft, configuration = m.configuration](const Progress& progress) {
    const auto& [x0, tf, intervals, k, options, bounds, samples] = checked;
    optim::CaptureProblem problem;
    try {
      problem = optim::glideslope_capture(*aircraft, *configuration, x0, tf, intervals, k);
    } catch (const std::exception& e) {
      throw RequestError(std::string("x0: no trim on a 3 deg glide path at its speed and height: ") + e.what());
    }
    problem.bounds = bounds;
    optim::GradientOptions o = options;
    o.on_iteration = [&](const optim::GradientIteration& it) {
      Reply r = reply_to(q, "progress");
      r.iterations(it.iteration);
      r.cost(it.cost);
      r.psi_norm(it.psi_norm);
      progress(r);
    };
    const optim::GradientResult result = optim::minimize_capture(problem, problem.constant(problem.criterion.trim), o);
    static constexpr std::array<const char*, 3> kStatus{"converged", "max_iterations", "stalled"};
    Reply r = reply_to(q, "ok", kStatus[static_cast<int>(result.status)]);
    r.controls().assign(result.theta.data(), result.theta.data() + problem.grid.parameters());  // the nodes, not tf
    if (samples > 0)
      for (const auto& s : optim::simulate_capture(problem, result.theta, samples)) {
        r.t().push_back(s.t);
        r.x().push_back(s.x[kXg]);
        r.y().push_back(s.x[kYg]);
        r.z().push_back(s.x[kZg]);
        r.heading().push_back(s.x[kPsi]);
      }
    r.iterations(static_cast<int>(result.history.size()) - 1);
    r.cost(result.evaluation.cost);
    r.psi_norm(result.history.back().psi_norm);
    const nav::IlsDeviation d = nav::ils_deviation(result.evaluation.xf.segment<3>(kXg), problem.criterion.ils);
    add_results(r, {{"J0", result.history.front().cost},
                    {"converged", result.status == optim::GradientStatus::kConverged ? 1.0 : 0.0},
                    {"forward_passes", static_cast<double>(result.evaluations)},
                    {"eps_r_tf", d.glideslope},
                    {"eps_k_tf", d.localizer},
                    {"nodes", static_cast<double>(problem.grid.nodes())},
                    {"tf", problem.grid_of(result.theta).tf},
                    {"held", static_cast<double>(result.held)}});
    return r;
  };
}

}  // namespace landsim::trajopt
