// docs/trajopt.md: the round trip of a ship_guidance request (docs/specification.md §14) to landsim-trajopt over DDS
// (this runtime, profile and transport) next to the in-process query. Starts its own trajopt on a free domain.
// Usage: bench_trajopt [requests = 1000]. Goal: round trip < 2 ms.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "client.hpp"
#include "landsim/guidance/min_time_guidance.hpp"

using namespace landsim;
using Clock = std::chrono::steady_clock;

namespace {

std::vector<guidance::GuidanceProblem> problems(int n) {
  guidance::GuidanceProblem p;  // bench_guidance's physical case
  p.airspeed = 89.2;
  p.on_line = {8.4, -5.9, 3.8, 9.2};
  p.bank_limit = 35 * std::numbers::pi / 180;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> z(-5000, 5000), psi(-std::numbers::pi, std::numbers::pi);
  std::vector<guidance::GuidanceProblem> ps(n, p);
  for (auto& q : ps) q.lateral_offset = z(rng), q.heading = psi(rng);
  return ps;
}

trajopt::Request request_of(const guidance::GuidanceProblem& g, int samples) {
  return trajopt::make_request("ship_guidance", {{"z0", g.lateral_offset}, {"psi0", g.heading}, {"airspeed", g.airspeed},
                                                 {"bank_limit", g.bank_limit}, {"ship_along", g.on_line.ship_along},
                                                 {"ship_across", g.on_line.ship_across}, {"wind_along", g.on_line.wind_along},
                                                 {"wind_across", g.on_line.wind_across}, {"samples", double(samples)}});
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void report(const char* what, const std::vector<double>& us) {
  std::printf("%-44s median %8.1f us  p90 %8.1f us  p99 %8.1f us  max %8.1f us  (n = %zu)\n", what, quantile(us, 0.5),
              quantile(us, 0.9), quantile(us, 0.99), quantile(us, 1.0), us.size());
}

}  // namespace

int main(int argc, char** argv) try {
  const int n = argc > 1 ? std::stoi(argv[1]) : 1000;
  const auto ps = problems(n);

  std::vector<double> local;
  for (int rep = 0; rep < 20; ++rep)
    for (const auto& p : ps) {
      const auto t0 = Clock::now();
      const auto prog = guidance::min_time_program(p);
      local.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      if (!prog.found) std::abort();
    }

  const int domain = landsim::dds::reserve_domain();
  const pid_t service = fork();
  if (service == 0) {
    const std::string program = std::string(LANDSIM_BIN_DIR) + "/landsim-trajopt", d = std::to_string(domain);
    execl(program.c_str(), program.c_str(), "--domain", d.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int code = 0;
  {
    trajopt::OptimizationClient client(domain, "bench-" + std::to_string(getpid()));
    if (!client.connect(std::chrono::seconds(30))) throw std::runtime_error("no trajopt answered");
    for (int samples : {0, 50}) {
      for (int i = 0; i < 50; ++i) client.call(request_of(ps[i], samples), std::chrono::seconds(10));  // warm-up
      std::vector<double> rtt, compute;
      for (const auto& p : ps) {
        const auto t0 = Clock::now();
        const trajopt::Reply r = client.call(request_of(p, samples), std::chrono::seconds(10));
        rtt.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        compute.push_back(r.compute_seconds() * 1e6);
        if (r.status() != "ok") throw std::runtime_error("reply: " + r.message().to_string());
      }
      const std::string label = "trajectory " + std::to_string(samples) + " steps";
      report(("round trip over DDS, " + label).c_str(), rtt);
      report(("  service compute (parse + solve + reply), " + label).c_str(), compute);
      if (quantile(rtt, 0.5) >= 2000) code = 1;
    }
  }
  report("in-process min_time_program", local);
  kill(service, SIGTERM);
  waitpid(service, nullptr, 0);
  std::printf("goal: round trip < 2 ms: %s\n", code == 0 ? "met (median)" : "NOT met");
  return code;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_trajopt: %s\n", e.what());
  return 2;
}
