#include "campaign_summary.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "landsim/campaign/summary.hpp"

namespace landsim::orchestrator {
namespace {

std::size_t column(const sim::Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return i;
  throw std::runtime_error("table '" + t.name + "' has no column '" + name + "'");
}

std::optional<double> number(const sim::Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) return *d;
  if (const auto* i = std::get_if<long long>(&c)) return static_cast<double>(*i);
  return std::nullopt;
}

campaign::Side side_of(const std::string& s) {
  if (s == "below") return campaign::Side::kBelow;
  if (s == "above") return campaign::Side::kAbove;
  return campaign::Side::kOutside;
}

}  // namespace

sim::Table summary_table(const sim::Table& runs, const sim::Table& limits, const std::vector<std::string>& variants) {
  sim::Table s{"summary",
               {"variant", "criterion", "column", "n", "landed", "mean", "sigma", "limit_low", "limit_high",
                "exceedances", "probability", "probability_lower", "probability_upper", "confidence",
                "required_probability", "meets"},
               {}};
  const std::size_t variant_col = column(runs, "variant"), status_col = column(runs, "status");
  for (const auto& variant : variants) {
    long n = 0, landed = 0;
    for (const auto& r : runs.rows) {
      if (std::get<std::string>(r[variant_col]) != variant) continue;
      ++n;
      landed += std::get<std::string>(r[status_col]) == "landed";
    }
    for (const auto& l : limits.rows) {
      const std::string criterion = std::get<std::string>(l[0]), name = std::get<std::string>(l[1]);
      const campaign::Side side = side_of(std::get<std::string>(l[2]));
      const auto low = number(l[3]), high = number(l[4]);
      const std::size_t c = column(runs, name);
      std::vector<double> samples;
      for (const auto& r : runs.rows)
        if (std::get<std::string>(r[variant_col]) == variant)
          if (const auto x = number(r[c])) samples.push_back(*x);
      const auto required = number(l[6]);
      const campaign::CriterionSummary sum =
          campaign::summarize(samples, {side, low.value_or(0.0), high.value_or(0.0)}, required.value_or(0.0));
      const auto value = [](double x) { return std::isfinite(x) ? sim::Cell{x} : sim::Cell{}; };
      std::vector<sim::Cell> row{variant, criterion, name, static_cast<long long>(n), static_cast<long long>(landed)};
      row.push_back(samples.empty() ? sim::Cell{} : value(sum.fit.mean));
      row.push_back(samples.size() < 2 ? sim::Cell{} : value(sum.fit.sigma));
      row.insert(row.end(), {l[3], l[4], static_cast<long long>(sum.exceedances)});
      if (samples.size() >= 2) {
        const auto& e = sum.estimate;
        row.insert(row.end(), {value(e.probability), value(e.lower), value(e.upper), e.confidence, l[6]});
        row.push_back(required ? sim::Cell{static_cast<long long>(sum.meets)} : sim::Cell{});
      } else {
        row.insert(row.end(), {sim::Cell{}, sim::Cell{}, sim::Cell{}, sim::Cell{}, l[6], sim::Cell{}});
      }
      s.rows.push_back(std::move(row));
    }
  }
  return s;
}

}  // namespace landsim::orchestrator
