#include "design_report.hpp"

#include <fstream>
#include <iostream>
#include <stdexcept>

#include "landsim/airframe/trim.hpp"
#include "landsim/control/aircraft_design.hpp"
#include "landsim/stability/step_response.hpp"
#include "landsim/sim/aircraft_file.hpp"

namespace landsim::orchestrator {

int design_report(const std::string& aircraft_file, const std::string& config, double airspeed, double height,
                  const std::string& responses_csv) {
  const auto ac = sim::load_aircraft(aircraft_file);
  const auto& cfg = ac.configuration(config);
  airframe::TrimRequest req;
  req.airspeed = airspeed;
  req.height = height;
  const auto t = airframe::trim(ac, cfg, req);
  const auto d = control::design_autopilot(airframe::jacobians(t.x, t.u, req.environment, ac, cfg), t.x);
  const auto& a = d.aircraft;
  std::cout << ac.name << " (" << config << ") at " << airspeed << " m/s, level flight, h " << height << " m\n"
            << "identified (short period): ny/δ = " << a.k_ny << " /(" << a.t << "² p² + 2·" << a.xi << "·" << a.t
            << " p + 1), ωz/δ gain " << a.k_wz << " 1/s, T_ωz " << a.t_wz << " s\n"
            << "pitch damper (23): μωz = " << d.pitch_damper << " → T " << d.damped.t << " s, ξ " << d.damped.xi
            << ", k_ny " << d.damped.k_ny << "\n"
            << "ny PI (52): k̄Δny " << d.ny_gains.k_delta << ", k̄и " << d.ny_gains.k_integral << " 1/s (kΔny "
            << d.k_delta_ny << " rad, kи " << d.k_integral_ny << " rad/s per unit ny)\n"
            << "ξopt (61) " << d.xi_opt << ", k_Vy (63) " << d.k_vy << " s/m, k_H (65) " << d.k_h << " 1/s\n"
            << "roll rate: k_ωx " << d.roll.k_wx << " 1/s, T_ωx " << d.roll.t_wx << " s; static (10): kΔγ "
            << d.roll_static.k_dgamma << ", kγ̇ " << d.roll_static.k_gammadot << " s; integral (26): k_i "
            << d.roll_integral.k_i << " 1/s, kγ " << d.roll_integral.k_gamma << "\n";
  std::cout << "loop                          Hurwitz  overshoot  settling  margins μk\n";
  for (const auto& l : d.loops) {
    std::printf("%-30s %-7s %6.2f %%  %6.2f s ", l.name.c_str(), l.hurwitz ? "yes" : "NO", 100 * l.overshoot,
                l.settling_time);
    for (double mu : l.margins) std::printf(" %.4f", mu);
    std::printf("\n");
  }
  if (!responses_csv.empty()) {
    std::ofstream csv(responses_csv);
    if (!csv) throw std::runtime_error("cannot create " + responses_csv);
    csv << "loop,t,y\n";
    const auto write = [&](const std::string& name, const stability::TransferFunction& w) {
      const auto r = stability::step_response(w, 40.0, 2001);
      for (std::size_t k = 0; k < r.t.size(); ++k) csv << '"' << name << "\"," << r.t[k] << "," << r.y[k] << "\n";
    };
    for (const auto& l : d.loops) write(l.name, l.closed_loop);
    // The journal's own cases beside ours: [L] Fig. 6, 7 (ξ̄ = 1, T̄ = 0.7 s), and the gains × 0.9.
    const double kv = control::vy_gain(1.0, 0.7), kh = control::height_gain(1.0, 0.7);
    write("[L] Fig. 6: Vy (30), (32)", control::vy_loop_simple(1.0, 0.7, kv));
    write("[L] Fig. 6: Vy, k_Vy x 0.9", control::vy_loop_simple(1.0, 0.7, 0.9 * kv));
    write("[L] Fig. 7: H (33), (38)", control::height_loop_simple(1.0, 0.7, kv, kh));
    write("[L] Fig. 7: H, k_H x 0.9", control::height_loop_simple(1.0, 0.7, kv, 0.9 * kh));
  }
  bool all = true;
  for (const auto& l : d.loops) all = all && l.hurwitz;
  return all ? 0 : 3;
}

}  // namespace landsim::orchestrator
