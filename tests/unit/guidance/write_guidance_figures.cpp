// docs/specification.md §14: writes the CSV behind docs/img/guidance_*.png (docs/tools/plot_guidance.py): the six
// examples of [S] Table 2 flown under the table's program and under the global one (Figs. 3–6), the phase plane of
// initial states with the table's region and the global structure (Fig. 2), and example 5 on the ground with the ship
// (Fig. 7). Usage: guidance_figures OUT_DIR
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

#include "landsim/guidance/program_simulation.hpp"
#include "landsim/guidance/seed_region_table.hpp"
#include "seed_example.hpp"

using namespace landsim;
using namespace landsim::guidance;

namespace {
constexpr double kExamples[6][2] = {{-1, 100}, {1, 100}, {3.5, -150}, {0, -150}, {-3, -150}, {-5, 150}};

void write_examples(const std::string& dir) {
  std::ofstream f(dir + "/guidance_examples.csv");
  f << "example,program,region,tau,z,psi,x,bank\n";
  for (int e = 0; e < 6; ++e) {
    const NormalisedProblem q = normalise(guidance_test::seed_problem(kExamples[e][0], kExamples[e][1]));
    for (const auto& [name, program] : {std::pair{"table", seed_program(q)}, std::pair{"global", min_time_program(q)}})
      for (const TrajectorySample& s : simulate_program(q, program, 0.02))
        f << e + 1 << ',' << name << ',' << program.region() << ',' << s.tau << ',' << s.state.z << ','
          << wrapped_heading(s.state.psi) << ',' << s.state.x << ',' << s.bank_sign << '\n';
  }
}

void write_regions(const std::string& dir) {
  std::ofstream f(dir + "/guidance_regions.csv");
  f << "z0,psi0,table_region,table_time,global_region,global_time\n";
  for (int i = 0; i <= 240; ++i)
    for (int j = 0; j <= 240; ++j) {
      const double z0 = -6 + 0.05 * i, psi0 = -180 + 1.5 * j;
      const NormalisedProblem q = normalise(guidance_test::seed_problem(z0, psi0));
      const BankProgram t = seed_program(q), g = min_time_program(q);
      f << z0 << ',' << psi0 * units::kDeg << ',' << region_name(seed_region(q)) << ','
        << (t.found ? t.total_time : NAN) << ',' << g.region() << ',' << g.total_time << '\n';
    }
}

// Example 5 in east–north metres: the ship from the origin on its track, the aircraft at ship + X i_П + Z j_П.
void write_ground_track(const std::string& dir) {
  const double deg = units::kDeg, line_azimuth = 67.5 * deg, track = 32.5 * deg, ship_speed = 20 * units::kKnot;
  const GuidanceProblem p = guidance_test::seed_problem(-3, -150);
  const NormalisedProblem q = normalise(p);
  const Normalisation s = normalisation(p);
  std::ofstream f(dir + "/guidance_ground_track.csv");
  f << "program,t,ship_east,ship_north,aircraft_east,aircraft_north\n";
  for (const auto& [name, program] : {std::pair{"table", seed_program(q)}, std::pair{"global", min_time_program(q)}})
    for (const TrajectorySample& x : simulate_program(q, program, 0.02, 1.0)) {
      const double t = x.tau * s.time_scale();
      const double se = ship_speed * t * std::sin(track), sn = ship_speed * t * std::cos(track);
      const double along = x.state.x * s.length_scale(), across = x.state.z * s.length_scale();
      const double ae = se + along * std::sin(line_azimuth) + across * std::cos(line_azimuth);
      const double an = sn + along * std::cos(line_azimuth) - across * std::sin(line_azimuth);
      f << name << ',' << t << ',' << se << ',' << sn << ',' << ae << ',' << an << '\n';
    }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: guidance_figures OUT_DIR\n";
    return 2;
  }
  write_examples(argv[1]);
  write_regions(argv[1]);
  write_ground_track(argv[1]);
  return 0;
}
