#include "landsim/airframe/validity.hpp"

#include <cmath>
#include <sstream>

#include "landsim/core/units.hpp"

namespace landsim::airframe {

std::optional<std::string> validity_violation(const State& x, const Evaluation<double>& e, const ValidityRange& v) {
  for (int i = 0; i < kStateSize; ++i)
    if (!std::isfinite(x[i])) return std::string(kStateNames[i]) + " is not finite";
  // The message is made only for a violation (a stream a frame was a cost of its own: issue 14).
  const auto text = [](const auto&... parts) {
    std::ostringstream s;
    (s << ... << parts);
    return s.str();
  };
  const auto deg = [](double r) { return r / units::kDeg; };
  if (e.alpha < v.alpha_min || e.alpha > v.alpha_max)
    return text("angle of attack ", deg(e.alpha), " deg outside ", deg(v.alpha_min), "…", deg(v.alpha_max), " deg");
  if (std::abs(e.beta) > v.beta_max) return text("sideslip ", deg(e.beta), " deg beyond ±", deg(v.beta_max), " deg");
  if (e.airspeed < v.airspeed_min || e.airspeed > v.airspeed_max)
    return text("airspeed ", e.airspeed, " m/s outside ", v.airspeed_min, "…", v.airspeed_max, " m/s");
  return std::nullopt;
}

}  // namespace landsim::airframe
