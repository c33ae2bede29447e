#include "run_folder.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "landsim/core/units.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;

void write_manifest(const std::string& dir, const sim::Scenario& s, const std::string& mode,
                    const std::vector<std::string>& lines) {
  fs::copy_file(s.file, fs::path(dir) / "scenario.yaml", fs::copy_options::overwrite_existing);
  fs::copy_file(s.aircraft_file, fs::path(dir) / "aircraft.yaml", fs::copy_options::overwrite_existing);
  std::ofstream m(fs::path(dir) / "manifest.txt");
  m << "landsim " << LANDSIM_VERSION << "\n"
    << "scenario " << s.file << "\n"
    << "aircraft " << s.aircraft_file << " (" << s.aircraft.name << ")\n"
    << "frame " << s.frame << " s\n"
    << "mode " << mode << "\n";
  for (const auto& l : lines) m << l << "\n";
  for (const auto& v : s.vehicles) m << "vehicle " << v.id << " " << v.name << " (" << v.configuration << ")\n";
}

void write_summary(const std::string& dir, const sim::Scenario& s, const sim::RunResult& r, double wall_seconds) {
  const double deg = units::kDeg;
  double sim_time = 0;
  for (const auto& v : r.vehicles) sim_time = std::max(sim_time, v.last.t);
  std::ofstream j(fs::path(dir) / "summary.json");
  j.precision(10);
  j << "{\n  \"sim_time_s\": " << sim_time << ",\n  \"wall_time_s\": " << wall_seconds << ",\n"
    << "  \"real_time_factor\": " << (wall_seconds > 0 ? sim_time / wall_seconds : 0.0) << ",\n  \"vehicles\": [";
  for (std::size_t i = 0; i < r.vehicles.size(); ++i) {
    const auto& v = r.vehicles[i];
    const auto& x = v.last.x;
    j << (i ? "," : "") << "\n    {\"id\": " << v.vehicle << ", \"name\": \"" << s.vehicle(v.vehicle).name
      << "\", \"end\": \"" << sim::end_reason_name(v.reason) << "\", \"message\": \"" << v.message << "\",\n"
      << "     \"t_s\": " << v.last.t << ", \"x_m\": " << x[kXg] << ", \"height_m\": " << x[kYg] << ", \"z_m\": "
      << x[kZg] << ", \"sink_rate_mps\": " << -v.last.climb_rate << ", \"airspeed_mps\": " << v.last.airspeed
      << ",\n     \"alpha_deg\": " << v.last.alpha / deg << ", \"pitch_deg\": " << x[kTheta] / deg
      << ", \"bank_deg\": " << x[kGamma] / deg << ", \"heading_deg\": " << x[kPsi] / deg;
    const sim::ApproachSummary& a = v.approach;  // SPEC §15 over the approach, in the landing's axes
    j << ",\n     \"approach\": {\"peak_load_factor\": " << a.peak_load_factor << ", \"max_glideslope_deviation_m\": "
      << a.max_glideslope_deviation << ", \"max_lateral_deviation_m\": " << a.max_lateral_deviation
      << ", \"bank_limit_exceedances\": " << a.bank_limit_exceedances << "}";
    if (v.reason == sim::EndReason::kTouchdown) {  // SPEC §15, in the runway's or the moving deck's axes
      const auto t = sim::evaluate_touchdown(v.landing, s.tolerances);
      j << ",\n     \"landed_on\": \"" << (s.vehicle(v.vehicle).lands_on_deck() ? "deck" : "runway")
        << "\", \"past_threshold_m\": " << t.past_threshold << ", \"lateral_m\": " << t.lateral
        << ", \"heading_error_deg\": " << t.heading_error / deg << ", \"within_tolerances\": "
        << (t.within_tolerances() ? "true" : "false") << ", \"violations\": [";
      for (std::size_t k = 0; k < t.violations.size(); ++k) j << (k ? ", " : "") << '"' << t.violations[k] << '"';
      j << "]";
    }
    j << "}";
  }
  j << "\n  ]\n}\n";
}

std::string summary_table(const sim::Scenario& s, const sim::RunResult& r) {
  std::ostringstream o;
  o << std::left << std::setw(26) << "vehicle" << std::setw(11) << "end" << std::right << std::setw(9) << "t, s"
    << std::setw(10) << "X, m" << std::setw(9) << "h, m" << std::setw(9) << "Z, m" << std::setw(9) << "V, m/s"
    << std::setw(10) << "sink m/s" << std::setw(9) << "ϑ, deg" << std::setw(9) << "γ, deg" << "\n";
  o << std::fixed << std::setprecision(1);
  for (const auto& v : r.vehicles) {
    const sim::Sample& landing = v.landing;
    const auto& x = landing.x;
    o << std::left << std::setw(26) << s.vehicle(v.vehicle).name << std::setw(11) << sim::end_reason_name(v.reason)
      << std::right << std::setw(9) << v.last.t << std::setw(10) << x[kXg] << std::setw(9) << x[kYg] << std::setw(9)
      << x[kZg] << std::setw(9) << v.last.airspeed << std::setw(10) << std::setprecision(2) << -v.last.climb_rate
      << std::setprecision(1) << std::setw(9) << x[kTheta] / units::kDeg << std::setw(9) << x[kGamma] / units::kDeg
      << "\n";
    if (!v.message.empty()) o << "    " << v.message << "\n";
    o << "    approach: peak ny " << std::setprecision(2) << v.approach.peak_load_factor << ", glideslope within "
      << std::setprecision(1) << v.approach.max_glideslope_deviation << " m (gear 30…300 m), |Z| within "
      << v.approach.max_lateral_deviation << " m (below 300 m), " << v.approach.bank_limit_exceedances
      << " frames beyond the bank limit\n";
    if (v.reason == sim::EndReason::kTouchdown) {
      const auto t = sim::evaluate_touchdown(landing, s.tolerances);
      o << "    touchdown " << t.past_threshold << " m past the " << (s.vehicle(v.vehicle).lands_on_deck() ? "deck's " : "")
        << "threshold: "
        << (t.within_tolerances() ? "within the tolerances" : "OUTSIDE the tolerances") << "\n";
      for (const auto& line : t.violations) o << "      " << line << "\n";
    }
  }
  return o.str();
}

}  // namespace landsim::orchestrator
