#include "landsim/sim/campaign_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "fields.hpp"

namespace landsim::sim {
namespace {

constexpr double kMaxSeed = 9007199254740992.0;  // 2^53
constexpr long kMaxRuns = 10000000;

// "5 m/s" → 5, "m/s": the number and the unit as written (a unit of docs/specification.md §0; the scenario checks that
// it is the dispersed key's).
NumberAndUnit number_with_unit(Fields& f, const std::string& key) {
  const std::string text = f.text(key);
  const auto n = split_quantity(text);
  if (!n) throw f.error(key, "expected a number with its unit, got '" + text + "'");
  if (!n->unit.empty() && !known_unit(n->unit)) throw f.error(key, "'" + n->unit + "' is not a unit of docs/scenario-file.md");
  return *n;
}

// The numbers of one distribution share one unit (as the sampled value is written with it).
double same_unit(Fields& f, const std::string& key, Distribution& d, bool first) {
  const NumberAndUnit n = number_with_unit(f, key);
  if (first) d.unit = n.unit;
  else if (n.unit != d.unit)
    throw f.error(key, "give it in the unit of the others (" + (d.unit.empty() ? std::string("none") : d.unit) + ")");
  return n.number;
}

Distribution read_distribution(Fields& f) {
  static const std::vector<std::string> kinds{"normal", "uniform", "truncated_normal", "choice", "uniform_integer"};
  std::vector<std::string> given, others;  // the distributions named, and the keys that are none
  for (const auto& k : f.keys()) {
    if (k == "key" || k == "offset") continue;
    (std::find(kinds.begin(), kinds.end(), k) != kinds.end() ? given : others).push_back(k);
  }
  if (given.empty() && others.size() == 1)
    throw f.error(others.front(), "unknown distribution: give normal, uniform, truncated_normal, choice or uniform_integer");
  if (given.size() != 1)
    throw f.error_here("give one distribution besides 'key': normal, uniform, truncated_normal, choice or uniform_integer");
  const std::string kind = given.front();
  Distribution d;
  if (kind == "choice") {
    d.kind = DistributionKind::kChoice;
    Fields c = f.child("choice");
    const auto values = c.list_of_words("values");
    if (values.empty()) throw c.error("values", "give at least one value");
    d.values = values;
    if (c.has("weights")) {
      d.weights = c.list_of_numbers("weights");
      if (d.weights.size() != d.values.size()) throw c.error("weights", "give one weight per value");
      double sum = 0;
      for (double w : d.weights) {
        if (!(w >= 0)) throw c.error("weights", "must not be negative");
        sum += w;
      }
      if (!(sum > 0)) throw c.error("weights", "must not all be zero");
    } else {
      d.weights.assign(d.values.size(), 1.0);
    }
    c.finish();
    return d;
  }
  Fields p = f.child(kind);
  if (kind == "normal" || kind == "truncated_normal") {
    d.kind = kind == "normal" ? DistributionKind::kNormal : DistributionKind::kTruncatedNormal;
    d.mean = same_unit(p, "mean", d, true);
    d.sigma = same_unit(p, "sigma", d, false);
    if (d.sigma < 0) throw p.error("sigma", "must not be negative");
  }
  if (kind != "normal") {
    const bool first = kind != "truncated_normal";
    d.low = same_unit(p, "low", d, first);
    d.high = same_unit(p, "high", d, false);
    if (!(d.low < d.high)) throw p.error("low", "must be below high");
  }
  if (kind == "uniform") d.kind = DistributionKind::kUniform;
  if (kind == "uniform_integer") {
    d.kind = DistributionKind::kUniformInteger;
    if (!d.unit.empty() || d.low != std::floor(d.low) || d.high != std::floor(d.high) || d.low < 0 || d.high > kMaxSeed)
      throw p.error("low", "uniform_integer takes whole numbers without a unit, 0…2^53");
  }
  if (d.kind == DistributionKind::kTruncatedNormal && !(d.mean >= d.low && d.mean <= d.high))
    throw p.error("mean", "must lie within low…high");
  p.finish();
  return d;
}

// A value of the distribution that the scenario must take: its centre (the mean, the middle, the first choice).
std::string central_text(const Distribution& d) {
  std::ostringstream s;
  s.precision(17);
  switch (d.kind) {
    case DistributionKind::kChoice: return d.values.front();
    case DistributionKind::kUniformInteger: s << static_cast<long long>(d.low); return s.str();
    case DistributionKind::kUniform: s << 0.5 * (d.low + d.high); break;
    default: s << d.mean; break;
  }
  return d.unit.empty() ? s.str() : s.str() + " " + d.unit;
}

std::string origin(const std::string& file, int line) { return file + ":" + std::to_string(line); }

}  // namespace

Campaign load_campaign(const std::string& file, const std::vector<Override>& sets, long runs) {
  Campaign c;
  c.file = file;
  try {
    c.text = read_text(file);
  } catch (const std::runtime_error& e) {
    throw InputError(file, 0, "(file)", e.what());
  }
  Fields root = parse_yaml(c.text, file);
  c.description = root.text_or("description", "");
  c.scenario_file = root.path("scenario");
  c.scenario_text = apply_overrides(root.file_text("scenario", c.scenario_file), c.scenario_file, sets);
  c.base = parse_scenario(c.scenario_text, c.scenario_file);  // the base scenario's own errors, as they are

  const double n = root.quantity("runs", Dimension::kNone);
  if (!(n >= 1 && n <= kMaxRuns) || n != std::floor(n)) throw root.error("runs", "must be a whole number, 1…10000000");
  c.runs = runs > 0 ? runs : static_cast<long>(n);
  const double seed = root.quantity("seed", Dimension::kNone);
  if (!(seed >= 0 && seed <= kMaxSeed) || seed != std::floor(seed)) throw root.error("seed", "must be a whole number, 0…2^53");
  c.seed = static_cast<std::uint64_t>(seed);

  if (root.has("variants")) {
    c.variants = root.list_of_words("variants");
    if (c.variants.empty()) throw root.error("variants", "give at least one (a vehicle name of the scenario)");
    for (std::size_t i = 0; i < c.variants.size(); ++i) {
      bool found = false;
      for (const auto& v : c.base.vehicles) found = found || v.name == c.variants[i];
      if (!found) throw root.error("variants", "'" + c.variants[i] + "' is not a vehicle of " + c.scenario_file);
      for (std::size_t j = 0; j < i; ++j)
        if (c.variants[j] == c.variants[i]) throw root.error("variants", "'" + c.variants[i] + "' is given twice");
    }
  } else {
    for (const auto& v : c.base.vehicles) c.variants.push_back(v.name);
  }

  if (root.has("dispersions")) {
    for (Fields d : root.list("dispersions")) {
      Dispersion dispersion;
      dispersion.key = d.text("key");
      dispersion.line = d.line();
      for (const auto& other : c.dispersions)
        if (other.key == dispersion.key) throw d.error("key", "'" + dispersion.key + "' is dispersed twice");
      KeyLookup found;
      try {
        found = find_key(c.scenario_text, c.scenario_file, dispersion.key);
      } catch (const InputError& e) {
        throw d.error("key", e.what());
      }
      if (!found.found)
        throw d.error("key", "'" + dispersion.key + "' does not exist in " + c.scenario_file + ": " + found.reason);
      dispersion.distribution = read_distribution(d);
      dispersion.offset = d.flag_or("offset", false);
      if (dispersion.offset && dispersion.distribution.kind == DistributionKind::kChoice)
        throw d.error("offset", "a choice of words is no offset");
      d.finish();
      // The scenario takes the distribution's centre: a wrong unit or a value it cannot have is found here.
      const Override centre{dispersion.key, central_text(dispersion.distribution), origin(file, dispersion.line),
                            dispersion.offset};
      try {
        (void)parse_scenario(apply_overrides(c.scenario_text, c.scenario_file, {centre}), c.scenario_file);
      } catch (const InputError& e) {
        throw d.error("key", "the scenario refuses " + dispersion.key + " = " + centre.value + ": " + e.what());
      }
      c.dispersions.push_back(std::move(dispersion));
    }
  }
  root.finish();
  return c;
}

}  // namespace landsim::sim
