#include "run_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <regex>
#include <sstream>

#include <fastrtps/config.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include "landsim/core/units.hpp"
#include "landsim_commit.h"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/output_file.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"
#include "landsim/sim/vehicle_frame.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // the keys in the order written

namespace {

// A file of the run folder from JSON: two-space indents, each byte that is not part of a well-formed UTF-8 sequence
// replaced by U+FFFD (a scenario's names are for reading, not a round trip), NaN and infinities as null (JSON has
// no such numbers: put() says why beside them).
void write_json(const fs::path& file, const Json& j) {
  sim::write_atomically(file.string(), j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
}

// value at j[key]; a NaN or an infinity is null there, and j["not_finite"][key] says which it was.
void put(Json& j, const std::string& key, double value) {
  j[key] = value;
  if (!std::isfinite(value)) j["not_finite"][key] = std::isnan(value) ? "NaN" : value > 0 ? "+infinity" : "-infinity";
}

// This process's command line (Linux: /proc/self/cmdline, its words NUL-separated).
std::vector<std::string> command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> words;
  for (std::string w; std::getline(in, w, '\0');) words.push_back(w);
  return words;
}

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? name : "";
}


// The files a run writes into its folder (docs/runtime.md "The run folder"); `csv`: one of the CSV files (the
// in-process runner's vehicle_N.csv, the recorder's topics and vehicle_N.csv).
bool run_file(const std::string& name, bool* csv) {
  static const std::regex tables(R"((vehicle_[0-9]+|vehicle_state|air_data|controls|vehicle_end|ship_state|events)\.csv)");
  static const std::regex others(
      R"((manifest\.txt|manifest\.json|summary\.json|scenario\.yaml|aircraft\.yaml)|)"
      R"(\.(manifest\.txt|manifest\.json|summary\.json)\.partial|)"
      R"((plant|atmosphere|ship|autopilot|pilot|recorder|trajopt)\.log)");
  *csv = std::regex_match(name, tables);
  return *csv || std::regex_match(name, others);
}

}  // namespace

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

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
    another_run = another_run || csv || name == "manifest.txt" || name == "manifest.json" || name == "summary.json";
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

  // The same for programs, with what a run's provenance needs besides (docs/runtime.md "The run folder").
  Json j;
  j["landsim"] = LANDSIM_VERSION;
  j["commit"] = LANDSIM_COMMIT;
  j["command_line"] = command_line();
  j["fast_dds"] = FASTRTPS_VERSION_STR;
  j["compiler"] = "gcc " __VERSION__;
  j["host"] = host_name();
  j["started_utc"] = utc_now();
  j["scenario"] = s.file;
  j["aircraft"] = {{"file", s.aircraft_file}, {"name", s.aircraft.name}};
  j["frame_s"] = s.frame;
  j["mode"] = mode;
  Json seeds = Json::object();
  if (const auto& turbulence = s.atmosphere.wind.turbulence()) seeds["turbulence"] = turbulence->seed();
  j["seeds"] = seeds;
  for (const auto& l : lines) {  // "domain 57": a key, then its value (a number where it is one)
    const std::string two_words = "started elsewhere ";
    const std::size_t space = l.rfind(two_words, 0) == 0 ? two_words.size() - 1 : l.find(' ');
    std::string key = l.substr(0, space), value = space == std::string::npos ? "" : l.substr(space + 1);
    std::replace(key.begin(), key.end(), ' ', '_');
    const bool whole = !value.empty() && value.find_first_not_of("0123456789") == std::string::npos && value.size() < 10;
    j[key] = whole ? Json(std::stol(value)) : Json(value);
  }
  Json vehicles = Json::array();
  for (const auto& v : s.vehicles) vehicles.push_back({{"id", v.id}, {"name", v.name}, {"configuration", v.configuration}});
  j["vehicles"] = vehicles;
  write_json(fs::path(dir) / "manifest.json", j);
}

ProcessUsage process_usage(const std::string& name, const struct rusage& u) {
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return {name, seconds(u.ru_utime) + seconds(u.ru_stime), u.ru_nvcsw, u.ru_nivcsw};
}

void write_summary(const std::string& dir, const sim::Scenario& s, const sim::RunResult& r, double wall_seconds,
                   const std::vector<ProcessUsage>& processes) {
  const double deg = units::kDeg;
  const double sim_time = r.flown();
  Json j;
  put(j, "sim_time_s", sim_time);
  put(j, "wall_time_s", wall_seconds);
  put(j, "real_time_factor", wall_seconds > 0 ? sim_time / wall_seconds : 0.0);
  if (!processes.empty()) {
    Json p = Json::object();
    for (const ProcessUsage& u : processes)
      p[u.name] = {{"cpu_s", u.cpu_s}, {"voluntary_switches", u.voluntary_switches},
                   {"involuntary_switches", u.involuntary_switches}};
    j["processes"] = p;
  }
  // What the touchdowns were judged against (docs/specification.md §15; the scenario's `tolerances:`) and the glide
  // path, for a reader that draws them (the run's report, libs/python/landsim).
  const sim::TouchdownTolerances& tol = s.tolerances;
  Json tolerances;
  put(tolerances, "threshold_x_m", tol.threshold_x);
  put(tolerances, "min_past_threshold_m", tol.min_past_threshold);
  put(tolerances, "max_past_threshold_m", tol.max_past_threshold);
  put(tolerances, "max_lateral_m", tol.max_lateral);
  put(tolerances, "max_sink_rate_mps", tol.max_sink);
  put(tolerances, "min_pitch_deg", tol.min_pitch / deg);
  put(tolerances, "max_pitch_deg", tol.max_pitch / deg);
  put(tolerances, "max_bank_deg", tol.max_bank / deg);
  put(tolerances, "max_heading_error_deg", tol.max_heading_error / deg);
  j["touchdown_tolerances"] = tolerances;
  put(j, "glideslope_deg", s.ils.glideslope_angle / deg);
  Json vehicles = Json::array();
  for (const auto& v : r.vehicles) {
    const auto& x = v.last.x;
    Json o;
    o["id"] = v.vehicle;
    o["name"] = s.vehicle(v.vehicle).name;
    o["end"] = std::string(sim::end_reason_name(v.reason));
    o["message"] = v.message;
    put(o, "t_s", v.last.t);
    put(o, "x_m", x[kXg]);
    put(o, "height_m", x[kYg]);
    put(o, "z_m", x[kZg]);
    put(o, "sink_rate_mps", -v.last.climb_rate);
    put(o, "airspeed_mps", v.last.airspeed);
    put(o, "alpha_deg", v.last.alpha / deg);
    put(o, "pitch_deg", x[kTheta] / deg);
    put(o, "bank_deg", x[kGamma] / deg);
    put(o, "heading_deg", x[kPsi] / deg);
    const sim::ApproachSummary& a = v.approach;  // docs/specification.md §15 over the approach, in the landing's axes
    Json approach;
    put(approach, "peak_load_factor", a.peak_load_factor);
    put(approach, "max_glideslope_deviation_m", a.max_glideslope_deviation);
    put(approach, "max_lateral_deviation_m", a.max_lateral_deviation);
    approach["bank_limit_exceedances"] = a.bank_limit_exceedances;
    o["approach"] = approach;
    if (v.reason == sim::EndReason::kTouchdown) {  // docs/specification.md §15, in the runway's or the moving deck's axes
      const auto t = sim::evaluate_touchdown(v.landing, s.tolerances);
      o["landed_on"] = s.vehicle(v.vehicle).lands_on_deck() ? "deck" : "runway";
      put(o, "past_threshold_m", t.past_threshold);
      put(o, "lateral_m", t.lateral);
      put(o, "heading_error_deg", t.heading_error / deg);
      o["within_tolerances"] = t.within_tolerances();
      o["violations"] = t.violations;
    }
    vehicles.push_back(o);
  }
  j["vehicles"] = vehicles;
  write_json(fs::path(dir) / "summary.json", j);  // the run's last file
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
      if (sim::moving_deck(s, s.vehicle(v.vehicle)))  // issue 17: judged against the deck's surface
        o << "    on the moving deck: sink " << std::setprecision(2) << t.sink_rate << " m/s relative to it (the deck "
          << (v.last.climb_rate + t.sink_rate >= 0 ? "rising" : "sinking") << " at " << std::abs(v.last.climb_rate + t.sink_rate)
          << " m/s), pitch " << std::setprecision(1) << t.pitch / units::kDeg << " deg to it (the deck's own "
          << std::setprecision(2) << (v.last.x[kTheta] - t.pitch) / units::kDeg << " deg along the line)\n"
          << std::setprecision(1);
      for (const auto& line : t.violations) o << "      " << line << "\n";
      const sim::Vehicle& flown = s.vehicle(v.vehicle);
      const bool pilots_flare_in_turbulence = flown.pilot_lands() && s.atmosphere.wind.turbulence().has_value();
      for (const auto& line : sim::touchdown_causes(t, flown.approach_speed(), pilots_flare_in_turbulence))
        o << "      " << line << "\n";
    }
  }
  return o.str();
}

}  // namespace landsim::orchestrator
