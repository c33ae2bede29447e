// The recovered-parameter tables of docs/pilot.md (docs/specification.md §9): identification of the synthetic pilots of
// identification_cases(), clean and with kStatedNoise over several noise seeds, printed as Markdown; with a path
// argument, also the noisy record of the first case and its identified fit as CSV (docs/tools/plot_pilot_fit.py).
//   pilot_identification_report [record.csv]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "landsim/pilot/identification.hpp"
#include "pilot/synthetic_record.hpp"

namespace lp = landsim::pilot;
namespace pt = landsim::pilot::testing;

namespace {

constexpr int kNoiseSeeds = 20;

void print_clean() {
  std::printf("| pilot | T_D true → found (s) | T1 (s) | τ (s) | K (rad/m) | rms residual (rad) | VAF |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& c : pt::identification_cases()) {
    const auto r = lp::identify(pt::synthetic_record(c.truth, pt::kFrameStep));
    const auto& t = c.truth;
    const auto& p = r.parameters;
    std::printf("| %s | %g → %.7f | %g → %.7f | %g → %.7f | %g → %.8f | %.1e | %.10f |\n", c.name.c_str(), t.td, p.td,
                t.t1, p.t1, t.tau, p.tau, t.gain, p.gain, r.rms_residual, r.variance_accounted_for);
  }
}

struct Spread {
  double sum = 0, sum2 = 0, worst = 0;
  int n = 0;
  void add(double e) { sum += e, sum2 += e * e, worst = std::max(worst, std::abs(e)), ++n; }
  double mean() const { return sum / n; }
  double sd() const { return std::sqrt(std::max(0.0, sum2 / n - mean() * mean())); }
};

void print_noisy() {
  std::printf("| pilot | T_D error %% (mean ± sd, worst abs.) | T1 error (s) | τ error (s) | T1 − τ error (s) | K error %% | VAF |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& c : pt::identification_cases()) {
    Spread td, t1, tau, lead, gain, vaf;
    for (int s = 0; s < kNoiseSeeds; ++s) {
      pt::MeasurementNoise noise = pt::kStatedNoise;
      noise.seed = 1000u + static_cast<unsigned>(s);
      const auto r = lp::identify(pt::synthetic_record(c.truth, pt::kFrameStep, {}, noise));
      const auto& p = r.parameters;
      td.add(100.0 * (p.td / c.truth.td - 1.0));
      t1.add(p.t1 - c.truth.t1);
      tau.add(p.tau - c.truth.tau);
      lead.add((p.t1 - p.tau) - (c.truth.t1 - c.truth.tau));
      gain.add(100.0 * (p.gain / c.truth.gain - 1.0));
      vaf.add(r.variance_accounted_for);
    }
    const auto cell = [](const Spread& s, int digits) {
      char b[96];
      std::snprintf(b, sizeof b, "%+.*f ± %.*f, %.*f", digits, s.mean(), digits, s.sd(), digits, s.worst);
      return std::string(b);
    };
    std::printf("| %s | %s | %s | %s | %s | %s | %.5f |\n", c.name.c_str(), cell(td, 2).c_str(), cell(t1, 4).c_str(),
                cell(tau, 4).c_str(), cell(lead, 4).c_str(), cell(gain, 3).c_str(), vaf.mean());
  }
}

void write_record(const char* path) {
  const pt::IdentificationCase c = pt::identification_cases().front();
  const lp::PilotRecord rec = pt::synthetic_record(c.truth, pt::kFrameStep, {}, pt::kStatedNoise);
  const auto r = lp::identify(rec);
  std::ofstream out(path);
  out << "# " << c.name << ": true T_D " << c.truth.td << " T1 " << c.truth.t1 << " tau " << c.truth.tau << " K "
      << c.truth.gain << "; found " << r.parameters.td << " " << r.parameters.t1 << " " << r.parameters.tau << " "
      << r.parameters.gain << "; VAF " << r.variance_accounted_for << "\n";
  out << "t,dh,ddelta,fit\n";
  for (std::size_t k = r.first_fitted; k < rec.output.size(); ++k)
    out << static_cast<double>(k) * rec.dt << ',' << rec.deviation[k] << ',' << rec.output[k] << ',' << r.fitted_output[k - r.first_fitted]
        << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("Clean records (%g s at dt = %g s):\n\n", pt::Excitation{}.duration, pt::kFrameStep);
  print_clean();
  std::printf("\nNoisy records (σ %g m on Δh, %g rad on Δδ; %d noise seeds):\n\n", pt::kStatedNoise.deviation,
              pt::kStatedNoise.output, kNoiseSeeds);
  print_noisy();
  if (argc > 1) write_record(argv[1]);
  return 0;
}
