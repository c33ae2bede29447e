// docs/specification.md §14: minimum-time guidance queries per second, in process (goal: one query < 10 µs). Random
// initial states and conditions drawn once; each iteration solves one problem from normalised inputs, and one from
// physical inputs (normalisation (5) included).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "landsim/guidance/min_time_guidance.hpp"

using namespace landsim::guidance;

namespace {

const std::vector<NormalisedProblem>& problems() {
  static const std::vector<NormalisedProblem> v = [] {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> z(-6, 6), psi(-std::numbers::pi, std::numbers::pi), drift(-0.5, 0.5),
        bank(20, 45);
    std::vector<NormalisedProblem> out(1024);
    for (auto& q : out) {
      q.start = {z(rng), psi(rng), 0.0};
      q.model = {drift(rng), drift(rng), std::tan(bank(rng) * std::numbers::pi / 180)};
      q.line_heading = std::asin(-q.model.drift_across);
    }
    return out;
  }();
  return v;
}

void BM_MinTimeProgram(benchmark::State& state) {
  const auto& ps = problems();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(min_time_program(ps[i++ % ps.size()]));
  }
  state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MinTimeProgram);

void BM_MinTimeProgramPhysical(benchmark::State& state) {
  GuidanceProblem p;
  p.airspeed = 89.2;
  p.on_line = {8.4, -5.9, 3.8, 9.2};
  p.bank_limit = 35 * std::numbers::pi / 180;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> z(-5000, 5000), psi(-std::numbers::pi, std::numbers::pi);
  std::vector<GuidanceProblem> ps(1024, p);
  for (auto& q : ps) q.lateral_offset = z(rng), q.heading = psi(rng);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(min_time_program(ps[i++ % ps.size()]));
  state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MinTimeProgramPhysical);

}  // namespace

BENCHMARK_MAIN();
