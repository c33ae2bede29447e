#include "landsim/pilot/flare_zone.hpp"

#include <algorithm>
#include <cmath>

namespace landsim::pilot {

const char* to_string(FlareOutcome o) {
  switch (o) {
    case FlareOutcome::kWithin: return "within";
    case FlareOutcome::kTooHard: return "too hard";
    case FlareOutcome::kTooLong: return "too long";
    case FlareOutcome::kTooShort: return "too short";
    case FlareOutcome::kTooSlow: return "too slow";
    case FlareOutcome::kOther: return "outside";
  }
  return "?";
}

FlareZone find_flare_zone(const FlareTrialFunction& fly, control::FlareThrust law, double k_y, const ZoneSearch& s) {
  FlareZone z;
  z.law = law;
  z.k_y = k_y;
  const auto passes = [&](double h) {
    ++z.trials;
    return fly(h, law, k_y).outcome == FlareOutcome::kWithin;
  };
  // Coarse scan; keep the widest run of passing heights.
  std::vector<double> heights;
  for (double h = s.lowest; h <= s.highest + 1e-9; h += s.scan_step) heights.push_back(h);
  std::vector<bool> ok;
  for (double h : heights) ok.push_back(passes(h));
  int best_first = -1, best_last = -1;
  for (int i = 0; i < static_cast<int>(heights.size());) {
    if (!ok[i]) { ++i; continue; }
    int j = i;
    while (j + 1 < static_cast<int>(heights.size()) && ok[j + 1]) ++j;
    if (best_first < 0 || j - i > best_last - best_first) best_first = i, best_last = j;
    i = j + 1;
  }
  if (best_first < 0) return z;  // nothing passed: an empty zone
  // Bisection on each edge between a failing and a passing height (the scan's ends count as edges).
  const auto edge = [&](double fail, double pass) {
    while (std::abs(pass - fail) > s.tolerance) {
      const double mid = 0.5 * (fail + pass);
      (passes(mid) ? pass : fail) = mid;
    }
    return pass;
  };
  z.h_min = best_first == 0 ? heights.front() : edge(heights[best_first - 1], heights[best_first]);
  z.h_max = best_last + 1 == static_cast<int>(heights.size()) ? heights.back()
                                                              : edge(heights[best_last + 1], heights[best_last]);
  return z;
}

FlareOptimum optimise_flare(const FlareTrialFunction& fly, const std::vector<control::FlareThrust>& laws,
                            const GainSearch& g, const ZoneSearch& s) {
  FlareOptimum r;
  const auto zone_at = [&](control::FlareThrust law, double log_k) {
    r.evaluated.push_back(find_flare_zone(fly, law, std::clamp(std::exp(log_k), g.k_min, g.k_max), s));
    const FlareZone& z = r.evaluated.back();
    if (r.best.k_y == 0 || z.relative_width() > r.best.relative_width()) r.best = z;
    return z.relative_width();
  };
  const double lo = std::log(g.k_min), hi = std::log(g.k_max);
  for (control::FlareThrust law : laws) {
    // Coarse log-spaced scan, then golden-section search in the bracket around the best coarse gain.
    const double step = (hi - lo) / (g.coarse - 1);
    int best = 0;
    double best_value = -1;
    for (int i = 0; i < g.coarse; ++i) {
      const double v = zone_at(law, lo + i * step);
      if (v > best_value) best_value = v, best = i;
    }
    double a = lo + std::max(best - 1, 0) * step, b = lo + std::min(best + 1, g.coarse - 1) * step;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - phi * (b - a), d = a + phi * (b - a);
    double fc = zone_at(law, c), fd = zone_at(law, d);
    for (int i = 0; i < g.golden_steps; ++i) {
      if (fc >= fd) {
        b = d, d = c, fd = fc, c = b - phi * (b - a), fc = zone_at(law, c);
      } else {
        a = c, c = d, fc = fd, d = a + phi * (b - a), fd = zone_at(law, d);
      }
    }
  }
  return r;
}

}  // namespace landsim::pilot
