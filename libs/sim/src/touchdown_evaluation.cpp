#include "landsim/sim/touchdown_evaluation.hpp"

#include <cmath>
#include <cstdio>

#include "landsim/control/lateral_guidance.hpp"
#include "landsim/core/units.hpp"
#include "landsim/nav/ils.hpp"

namespace landsim::sim {
namespace {

std::string format(const char* what, double value, const char* relation, double limit, const char* unit) {
  char line[128];
  std::snprintf(line, sizeof line, "%s %.2f %s %s %.2f %s", what, value, unit, relation, limit, unit);
  return line;
}

}  // namespace

std::vector<std::string> touchdown_causes(const TouchdownReport& r, double approach_speed,
                                          bool pilots_flare_in_turbulence) {
  if (r.within_tolerances()) return {};
  constexpr double kKnot = units::kKnot;
  const double deficit = (approach_speed - r.airspeed) / kKnot;  // kt below the approach speed
  std::vector<std::string> causes;
  char line[256];
  if (!r.within.pitch && r.pitch > 0 && deficit >= 10) {
    std::snprintf(line, sizeof line,
                  "why: touchdown %.0f kt below the approach speed of %.0f kt — a slow 747 lands nose-high (Boeing: "
                  "tail strikes at 10-12 deg of pitch when 10-15 kt below Vref; docs/touchdown.md)",
                  deficit, approach_speed / kKnot);
    causes.push_back(line);
  }
  std::size_t explained = causes.size();  // the pitch
  const int flare_limits = !r.within.sink + !r.within.not_long + !r.within.not_short;
  if (pilots_flare_in_turbulence && flare_limits > 0) {
    causes.push_back(
        "why: the pilot flew his own flare in turbulence — [A]'s law (docs/specification.md §10) takes the elevator from the height "
        "below H_flare, with no sink-rate term but its lead T1, and over the seed's ranges it lands within in about "
        "half the draws of light turbulence (docs/pilot-landing.md \"A takeover in the weather\")");
    explained += flare_limits;
  }
  if (r.violations.size() > explained) {
    const char* which = causes.empty() ? "the touchdown state" : "for the other limits, the touchdown state";
    if (std::isfinite(deficit))
      std::snprintf(line, sizeof line, "why: %s shows no cause (touchdown at %.0f kt, %.0f kt %s the approach speed)",
                    which, r.airspeed / kKnot, std::abs(deficit), deficit >= 0 ? "below" : "above");
    else
      std::snprintf(line, sizeof line, "why: %s shows no cause (touchdown at %.0f kt)", which, r.airspeed / kKnot);
    causes.push_back(line);
  }
  return causes;
}

TouchdownReport evaluate_touchdown(const Sample& s, const TouchdownTolerances& tol) {
  TouchdownReport r;
  r.sink_rate = -s.climb_rate;
  r.past_threshold = s.x[kXg] - tol.threshold_x;
  r.lateral = s.x[kZg];
  r.airspeed = s.airspeed;
  r.pitch = s.x[kTheta];
  r.bank = s.x[kGamma];
  r.heading_error = s.x[kPsi];
  const double deg = units::kDeg;
  auto& v = r.violations;
  auto& w = r.within;
  if (!(w.not_short = r.past_threshold >= tol.min_past_threshold))
    v.push_back(format("touchdown", r.past_threshold, "<", tol.min_past_threshold, "m past the threshold"));
  if (!(w.not_long = r.past_threshold <= tol.max_past_threshold))
    v.push_back(format("touchdown", r.past_threshold, ">", tol.max_past_threshold, "m past the threshold"));
  if (!(w.lateral = std::abs(r.lateral) <= tol.max_lateral))
    v.push_back(format("lateral offset", r.lateral, "beyond ±", tol.max_lateral, "m"));
  if (!(w.sink = r.sink_rate <= tol.max_sink)) v.push_back(format("sink rate", r.sink_rate, ">", tol.max_sink, "m/s"));
  w.pitch = r.pitch >= tol.min_pitch && r.pitch <= tol.max_pitch;
  if (r.pitch < tol.min_pitch) v.push_back(format("pitch", r.pitch / deg, "<", tol.min_pitch / deg, "deg"));
  if (r.pitch > tol.max_pitch) v.push_back(format("pitch", r.pitch / deg, ">", tol.max_pitch / deg, "deg"));
  if (!(w.bank = std::abs(r.bank) <= tol.max_bank))
    v.push_back(format("bank", r.bank / deg, "beyond ±", tol.max_bank / deg, "deg"));
  if (!(w.heading = std::abs(r.heading_error) <= tol.max_heading_error))
    v.push_back(format("heading error", r.heading_error / deg, "beyond ±", tol.max_heading_error / deg, "deg"));
  return r;
}

void ApproachMonitor::add(const Sample& s) {
  // The final approach begins where the glideslope is captured: the first frame within a tenth of its linear zone
  // (docs/specification.md §3) or across it. What comes before — vectoring, localizer capture, the ship approach — is
  // not counted.
  const double deviation = nav::ils_deviation({s.x[kXg], s.x[kYg], s.x[kZg]}, ils_).glideslope;
  const bool crossed = last_glideslope_ && (deviation > 0) != (*last_glideslope_ > 0);
  last_glideslope_ = deviation;
  final_ = final_ || crossed || std::abs(deviation) < 0.1 * ils_.glideslope_linear_zone;
  if (!final_) return;
  a_.peak_load_factor = std::max(a_.peak_load_factor, s.normal_load_factor);
  const double h = s.gear_height;
  if (h < 300.0) a_.max_lateral_deviation = std::max(a_.max_lateral_deviation, std::abs(s.x[kZg]));
  if (h > 30.0 && h < 300.0) {  // on the glideslope, before the flare: the true path through the aim point
    a_.max_glideslope_deviation =
        std::max(a_.max_glideslope_deviation, std::abs(s.x[kYg] - nav::glideslope_height(s.x[kXg], ils_)));
  }
  if (std::abs(s.x[kGamma]) > control::bank_limit(h) * 1.001) ++a_.bank_limit_exceedances;
}

}  // namespace landsim::sim
