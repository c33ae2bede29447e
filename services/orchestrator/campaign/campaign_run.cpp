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
// criteria — each with the quantity it holds, its unit and its label (campaign.db's `columns` table).
const std::vector<RunsColumn> kFigures{
    {"sink_rate_mps", "figure", "touchdown.sink_rate", "m/s", "sink rate at touchdown"},
    {"past_threshold_m", "figure", "touchdown.past_threshold", "m", "touchdown past the threshold"},
    {"lateral_m", "figure", "touchdown.lateral", "m", "lateral touchdown Zg (positive right)"},
    {"airspeed_mps", "figure", "touchdown.airspeed", "m/s", "airspeed at touchdown"},
    {"pitch_deg", "figure", "touchdown.pitch", "deg", "pitch at touchdown"},
    {"bank_deg", "figure", "touchdown.bank", "deg", "bank at touchdown"},
    {"heading_error_deg", "figure", "touchdown.heading_error", "deg", "heading error at touchdown"},
    {"touchdown_time_s", "figure", "touchdown.time", "s", "time of touchdown"},
    {"peak_load_factor", "figure", "approach.peak_load_factor", "1", "peak normal load factor on the final approach"},
    {"max_glideslope_deviation_m", "figure", "approach.max_glideslope_deviation", "m",
     "largest glideslope deviation (gear 30…300 m)"},
    {"max_lateral_deviation_m", "figure", "approach.max_lateral_deviation", "m", "largest |Z| (gear below 300 m)"},
    {"bank_limit_exceedances", "figure", "approach.bank_limit_exceedances", "1", "frames beyond the bank limit"},
    {"pass_short", "criterion", "criterion.short", "1", "not short of the touchdown zone"},
    {"pass_long", "criterion", "criterion.long", "1", "not beyond the touchdown zone"},
    {"pass_lateral", "criterion", "criterion.lateral", "1", "within the lateral limit"},
    {"pass_sink", "criterion", "criterion.sink", "1", "within the sink-rate limit"},
    {"pass_pitch", "criterion", "criterion.pitch", "1", "within the pitch limits"},
    {"pass_bank", "criterion", "criterion.bank", "1", "within the bank limit"},
    {"pass_heading", "criterion", "criterion.heading", "1", "within the heading limit"},
    {"pass_all", "criterion", "criterion.all", "1", "within every limit"}};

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

std::vector<RunsColumn> runs_schema(const sim::Campaign& c) {
  std::vector<RunsColumn> columns{{"run", "key", "run", "", "run"},
                                  {"variant", "key", "variant", "", "variant"},
                                  {"seed", "key", "seed", "", "the run's seed"},
                                  {"status", "key", "status", "", "status"},
                                  {"reason", "key", "reason", "", "why it did not land"}};
  for (const auto& d : c.dispersions) columns.push_back({d.key, "dispersion", d.key, d.distribution.unit, d.key});
  columns.insert(columns.end(), kFigures.begin(), kFigures.end());
  return columns;
}

std::vector<std::string> runs_columns(const sim::Campaign& c) {
  std::vector<std::string> names;
  for (const auto& column : runs_schema(c)) names.push_back(column.name);
  return names;
}

sim::Table columns_table(const sim::Campaign& c) {
  sim::Table t{"columns", {"name", "role", "quantity", "unit", "label"}, {}};
  for (const auto& column : runs_schema(c))
    t.rows.push_back({column.name, column.role, column.quantity, column.unit, column.label});
  return t;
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
