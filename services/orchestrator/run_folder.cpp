#include "run_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <regex>
#include <sstream>

#include "json_text.hpp"
#include "landsim/core/units.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/output_file.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;

namespace {

// The files a run writes into its folder (docs/runtime.md "The run folder"); `csv`: one of the CSV files (the
// in-process runner's vehicle_N.csv, the recorder's topics and vehicle_N.csv).
bool run_file(const std::string& name, bool* csv) {
  static const std::regex tables(R"((vehicle_[0-9]+|vehicle_state|air_data|controls|vehicle_end|ship_state|events)\.csv)");
  static const std::regex others(
      R"((manifest\.txt|summary\.json|scenario\.yaml|aircraft\.yaml)|\.(manifest\.txt|summary\.json)\.partial|)"
      R"((plant|atmosphere|ship|autopilot|pilot|recorder|trajopt)\.log)");
  *csv = std::regex_match(name, tables);
  return *csv || std::regex_match(name, others);
}

}  // namespace

void prepare_run_folder(const std::string& dir, bool force, bool recorder_elsewhere) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) return;  // a new folder (or no folder: creating it names the problem)
  std::vector<fs::path> found;
  bool another_run = false;
  for (const auto& entry : fs::directory_iterator(dir)) {
    bool csv = false;
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || !run_file(name, &csv) || (csv && recorder_elsewhere)) continue;
    found.push_back(entry.path());
    another_run = another_run || csv || name == "manifest.txt" || name == "summary.json";
  }
  if (!another_run) return;
  std::sort(found.begin(), found.end());
  if (!force) {
    std::string names;
    for (const auto& f : found) names += (names.empty() ? "" : ", ") + f.filename().string();
    throw UsageError("the run folder '" + dir + "' holds another run (" + names +
                     "); give another --out, or --force to remove that run's files first");
  }
  for (const auto& f : found) fs::remove(f);  // throws naming the file if it cannot
}

void write_manifest(const std::string& dir, const sim::Scenario& s, const std::string& mode,
                    const std::vector<std::string>& lines) {
  const fs::path scenario = fs::path(dir) / "scenario.yaml";  // already there: the concrete one of `run --set`
  if (!fs::exists(scenario) || !fs::equivalent(s.file, scenario))
    fs::copy_file(s.file, scenario, fs::copy_options::overwrite_existing);
  fs::copy_file(s.aircraft_file, fs::path(dir) / "aircraft.yaml", fs::copy_options::overwrite_existing);
  std::ostringstream m;
  m << "landsim " << LANDSIM_VERSION << "\n"
    << "scenario " << s.file << "\n"
    << "aircraft " << s.aircraft_file << " (" << s.aircraft.name << ")\n"
    << "frame " << s.frame << " s\n"
    << "mode " << mode << "\n";
  for (const auto& l : lines) m << l << "\n";
  for (const auto& v : s.vehicles) m << "vehicle " << v.id << " " << v.name << " (" << v.configuration << ")\n";
  sim::write_atomically((fs::path(dir) / "manifest.txt").string(), m.str());
}

ProcessUsage process_usage(const std::string& name, const struct rusage& u) {
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return {name, seconds(u.ru_utime) + seconds(u.ru_stime), u.ru_nvcsw, u.ru_nivcsw};
}

void write_summary(const std::string& dir, const sim::Scenario& s, const sim::RunResult& r, double wall_seconds,
                   const std::vector<ProcessUsage>& processes) {
  const double deg = units::kDeg;
  const auto n = json_number;
  double sim_time = 0;
  for (const auto& v : r.vehicles) sim_time = std::max(sim_time, v.last.t);
  std::ostringstream j;
  j << "{\n  \"sim_time_s\": " << n(sim_time) << ",\n  \"wall_time_s\": " << n(wall_seconds) << ",\n"
    << "  \"real_time_factor\": " << n(wall_seconds > 0 ? sim_time / wall_seconds : 0.0) << ",\n";
  if (!processes.empty()) {
    j << "  \"processes\": {";
    for (std::size_t i = 0; i < processes.size(); ++i) {
      const ProcessUsage& u = processes[i];
      j << (i ? ", " : "") << json_string(u.name) << ": {\"cpu_s\": " << n(u.cpu_s)
        << ", \"voluntary_switches\": " << u.voluntary_switches << ", \"involuntary_switches\": " << u.involuntary_switches
        << "}";
    }
    j << "},\n";
  }
  j << "  \"vehicles\": [";
  for (std::size_t i = 0; i < r.vehicles.size(); ++i) {
    const auto& v = r.vehicles[i];
    const auto& x = v.last.x;
    j << (i ? "," : "") << "\n    {\"id\": " << v.vehicle << ", \"name\": " << json_string(s.vehicle(v.vehicle).name)
      << ", \"end\": " << json_string(std::string(sim::end_reason_name(v.reason))) << ", \"message\": " << json_string(v.message)
      << ",\n     \"t_s\": " << n(v.last.t) << ", \"x_m\": " << n(x[kXg]) << ", \"height_m\": " << n(x[kYg])
      << ", \"z_m\": " << n(x[kZg]) << ", \"sink_rate_mps\": " << n(-v.last.climb_rate)
      << ", \"airspeed_mps\": " << n(v.last.airspeed) << ",\n     \"alpha_deg\": " << n(v.last.alpha / deg)
      << ", \"pitch_deg\": " << n(x[kTheta] / deg) << ", \"bank_deg\": " << n(x[kGamma] / deg)
      << ", \"heading_deg\": " << n(x[kPsi] / deg);
    const sim::ApproachSummary& a = v.approach;  // SPEC §15 over the approach, in the landing's axes
    j << ",\n     \"approach\": {\"peak_load_factor\": " << n(a.peak_load_factor)
      << ", \"max_glideslope_deviation_m\": " << n(a.max_glideslope_deviation)
      << ", \"max_lateral_deviation_m\": " << n(a.max_lateral_deviation)
      << ", \"bank_limit_exceedances\": " << a.bank_limit_exceedances << "}";
    if (v.reason == sim::EndReason::kTouchdown) {  // SPEC §15, in the runway's or the moving deck's axes
      const auto t = sim::evaluate_touchdown(v.landing, s.tolerances);
      j << ",\n     \"landed_on\": \"" << (s.vehicle(v.vehicle).lands_on_deck() ? "deck" : "runway")
        << "\", \"past_threshold_m\": " << n(t.past_threshold) << ", \"lateral_m\": " << n(t.lateral)
        << ", \"heading_error_deg\": " << n(t.heading_error / deg) << ", \"within_tolerances\": "
        << (t.within_tolerances() ? "true" : "false") << ", \"violations\": [";
      for (std::size_t k = 0; k < t.violations.size(); ++k) j << (k ? ", " : "") << json_string(t.violations[k]);
      j << "]";
    }
    j << "}";
  }
  j << "\n  ]\n}\n";
  sim::write_atomically((fs::path(dir) / "summary.json").string(), j.str());  // the run's last file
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
