#include "flare_zone_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "landsim/pilot/parameter_ranges.hpp"
#include "landsim/sim/flare_trial.hpp"

namespace landsim::orchestrator {
namespace {

const char* law_name(control::FlareThrust law) {
  static const char* names[] = {"R1", "R2", "R3", "R4"};
  return names[static_cast<int>(law)];
}

void print_zone(const pilot::FlareZone& z) {
  std::cout << "  " << law_name(z.law) << "  K_y " << std::setw(6) << std::setprecision(3) << z.k_y / units::kDeg
            << " deg/m  ";
  if (z.empty()) {
    std::cout << "no allowable flare height\n";
    return;
  }
  std::cout << "zone " << std::setprecision(1) << z.h_min << " … " << z.h_max << " m, H_opt " << z.optimum()
            << " m, ΔH/H_opt " << std::setprecision(3) << z.relative_width() << "  (" << z.trials << " flights)\n";
}

}  // namespace

int flare_zone_report(const std::string& scenario_file, const std::string& chart_csv, int chart_points,
                      std::optional<int> vehicle) {
  sim::FlareTrialSetup setup{sim::load_scenario(scenario_file), sim::flare_zone_tolerances()};
  if (!vehicle && setup.scenario.vehicles.front().lands_on_deck()) vehicle = 1;  // its trim is no glideslope's
  if (vehicle) {  // that vehicle's pilot in the nominal air of its landing (on the deck: the ship's air over it)
    if (*vehicle < 1 || *vehicle > static_cast<int>(setup.scenario.vehicles.size()))
      throw std::invalid_argument(scenario_file + ": there is no vehicle " + std::to_string(*vehicle));
    const sim::Vehicle& v = setup.scenario.vehicle(*vehicle);
    if (!v.pilot) throw std::invalid_argument(scenario_file + ": vehicle " + std::to_string(*vehicle) + " has no 'pilot'");
    setup = sim::nominal_landing(setup.scenario, v, setup.tolerances);
  }
  if (!setup.scenario.vehicles.front().pilot)
    throw std::invalid_argument(scenario_file + ": vehicle 1 has no 'pilot' to find the flare zone of");
  const auto fly = sim::flare_trials(setup);
  const std::vector<control::FlareThrust> laws{control::FlareThrust::kR1, control::FlareThrust::kR2,
                                               control::FlareThrust::kR3, control::FlareThrust::kR4};
  const pilot::GainSearch gains{pilot::kFlareRanges.gain.min, pilot::kFlareRanges.gain.max};
  const auto& p = setup.scenario.vehicles.front().pilot->flare;
  std::cout << std::fixed << std::setprecision(2) << "flare-height zones (docs/specification.md §10) for the pilot T_D " << p.td << " s, T1 " << p.t1
            << " s, τ " << p.tau << " s; touchdown " << setup.tolerances.min_past_threshold << "…"
            << setup.tolerances.max_past_threshold << " m past the threshold, sink ≤ " << setup.tolerances.max_sink
            << " m/s, airspeed ≥ approach − " << setup.max_speed_loss / units::kKnot << " kt\n";
  const pilot::FlareOptimum best = pilot::optimise_flare(fly, laws, gains);
  for (control::FlareThrust law : laws) {  // each law's best zone
    const pilot::FlareZone* b = nullptr;
    for (const auto& z : best.evaluated)
      if (z.law == law && (!b || z.relative_width() > b->relative_width())) b = &z;
    if (b) print_zone(*b);
  }
  std::cout << "optimum:\n";
  print_zone(best.best);
  if (!chart_csv.empty()) {
    std::ofstream csv(chart_csv);
    csv << "law,k_y_deg_per_m,h_min,h_max\n";
    for (control::FlareThrust law : laws)
      for (int i = 0; i < chart_points; ++i) {
        const double k = std::clamp(gains.k_min * std::pow(gains.k_max / gains.k_min, i / double(chart_points - 1)),
                                    gains.k_min, gains.k_max);
        const auto z = pilot::find_flare_zone(fly, law, k);
        csv << law_name(law) << ',' << k / units::kDeg << ',' << (z.empty() ? NAN : z.h_min) << ','
            << (z.empty() ? NAN : z.h_max) << '\n';
      }
  }
  return 0;
}

}  // namespace landsim::orchestrator
