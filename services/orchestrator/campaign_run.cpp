#include "campaign_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "runtime_module.hpp"
#include "landsim/core/units.hpp"
#include "landsim/sim/campaign_draw.hpp"
#include "landsim/sim/desired_trajectory.hpp"
#include "landsim/sim/input_error.hpp"
#include "landsim/sim/output_file.hpp"
#include "landsim/sim/runner.hpp"
#include "landsim/sim/touchdown_evaluation.hpp"

namespace landsim::orchestrator {
namespace fs = std::filesystem;
namespace {

// The columns after the dispersed values: docs/specification.md §15's touchdown figures, the approach figures, the
// criteria.
const std::vector<std::string> kFigures{
    "sink_rate_mps", "past_threshold_m", "lateral_m", "airspeed_mps", "pitch_deg", "bank_deg", "heading_error_deg",
    "touchdown_time_s", "peak_load_factor", "max_glideslope_deviation_m", "max_lateral_deviation_m",
    "bank_limit_exceedances", "pass_short", "pass_long", "pass_lateral", "pass_sink", "pass_pitch", "pass_bank",
    "pass_heading", "pass_all"};

struct Outcome {
  std::string status, reason;
  const sim::VehicleResult* result = nullptr;
};

std::vector<sim::Cell> row(const sim::Campaign& c, long run, const std::string& variant,
                           const std::vector<sim::DrawnValue>& values, const Outcome& o, const sim::Scenario* s) {
  std::vector<sim::Cell> r{static_cast<long long>(run), variant, static_cast<long long>(sim::run_seed(c.seed, run)),
                           o.status, o.reason};
  for (const auto& v : values) {
    if (!v.number) r.emplace_back(v.text);
    else if (v.integer) r.emplace_back(static_cast<long long>(*v.number));
    else r.emplace_back(*v.number);
  }
  if (o.status != "landed") {
    r.resize(r.size() + kFigures.size());  // NULL: no touchdown
    return r;
  }
  const sim::TouchdownReport t = sim::evaluate_touchdown(o.result->landing, s->tolerances);
  const auto& a = o.result->approach;
  const double deg = units::kDeg;
  for (double x : {t.sink_rate, t.past_threshold, t.lateral, t.airspeed, t.pitch / deg, t.bank / deg,
                   t.heading_error / deg, o.result->last.t, a.peak_load_factor, a.max_glideslope_deviation,
                   a.max_lateral_deviation})
    r.emplace_back(x);
  r.emplace_back(static_cast<long long>(a.bank_limit_exceedances));
  const auto& w = t.within;
  for (bool ok : {w.not_short, w.not_long, w.lateral, w.sink, w.pitch, w.bank, w.heading, t.within_tolerances()})
    r.emplace_back(static_cast<long long>(ok));
  return r;
}

void write_rows(const sim::Campaign& c, long run, const std::string& dir, std::vector<std::vector<sim::Cell>> rows) {
  const std::string file = rows_file_of(dir, run), partial = file + ".partial";
  fs::remove(partial);
  sim::write_sqlite(partial, {sim::Table{"runs", runs_columns(c), std::move(rows)}});
  fs::rename(partial, file);  // present means done (docs/campaigns.md "Interrupted and started again")
}

std::string status_of(sim::EndReason r) {
  return r == sim::EndReason::kTouchdown ? "landed" : r == sim::EndReason::kDiverged ? "diverged" : "end_time";
}

}  // namespace

std::string run_folder_of(const std::string& dir, long run) {
  char name[32];
  std::snprintf(name, sizeof name, "%04ld", run);
  return (fs::path(dir) / "runs" / name).string();
}

std::string rows_file_of(const std::string& dir, long run) { return run_folder_of(dir, run) + "/rows.db"; }

std::vector<std::string> runs_columns(const sim::Campaign& c) {
  std::vector<std::string> columns{"run", "variant", "seed", "status", "reason"};
  for (const auto& d : c.dispersions) columns.push_back(d.key);
  columns.insert(columns.end(), kFigures.begin(), kFigures.end());
  return columns;
}

void fly_campaign_run(const sim::Campaign& c, long run, const std::string& dir, bool distributed) {
  const std::string folder = run_folder_of(dir, run);
  fs::create_directories(folder);
  const auto values = sim::draw_run(c, run);
  const std::string scenario_file = folder + "/scenario.yaml";
  std::vector<std::vector<sim::Cell>> rows;
  const auto refused = [&](const std::string& why) {
    for (const auto& variant : c.variants) rows.push_back(row(c, run, variant, values, {"refused", why}, nullptr));
    write_rows(c, run, dir, std::move(rows));
  };
  std::string text;
  try {
    text = sim::apply_overrides(c.scenario_text, c.scenario_file, sim::as_overrides(c, values), c.variants);
  } catch (const sim::InputError& e) {
    return refused(e.what());
  }
  sim::write_atomically(scenario_file, "# run " + std::to_string(run) + " of the campaign " + c.file + " (seed " +
                                           std::to_string(sim::run_seed(c.seed, run)) +
                                           "): `landsim run` this file to fly it again\n" + text);
  sim::Scenario s;
  try {
    s = sim::parse_scenario(text, scenario_file);  // the saved text, as `landsim run` on the file reads it
  } catch (const sim::InputError& e) {
    return refused(e.what());
  }
  sim::RunResult result;
  if (distributed) {
    DistributedOptions o;
    o.out = folder + "/run";
    o.quiet = true;
    o.result = &result;
    s.file = scenario_file;
    const int code = runtime().run_distributed(s, o);
    if (code != 0 && code != 3) {
      for (const auto& variant : c.variants)
        rows.push_back(row(c, run, variant, values, {"failed", "the distributed run ended with exit " +
                                                                    std::to_string(code) + " (" + o.out + ")"}, &s));
      return write_rows(c, run, dir, std::move(rows));
    }
  } else {
    result = sim::run_in_process(s, [](const sim::Sample&) {}, sim::desired_trajectory_solver(s), sim::regulator_solver(s));
  }
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    const auto& v = result.vehicles[i];
    rows.push_back(row(c, run, s.vehicles[i].name, values, {status_of(v.reason), v.message, &v}, &s));
  }
  write_rows(c, run, dir, std::move(rows));
}

void write_failed_run(const sim::Campaign& c, long run, const std::string& dir, const std::string& reason) {
  const auto values = sim::draw_run(c, run);
  std::vector<std::vector<sim::Cell>> rows;
  for (const auto& variant : c.variants) rows.push_back(row(c, run, variant, values, {"failed", reason}, nullptr));
  fs::create_directories(run_folder_of(dir, run));
  write_rows(c, run, dir, std::move(rows));
}

}  // namespace landsim::orchestrator
