#include "trim_report.hpp"

#include <fstream>
#include <iostream>

#include "landsim/airframe/modes.hpp"
#include "landsim/airframe/trim.hpp"
#include "landsim/core/units.hpp"
#include "landsim/sim/aircraft_file.hpp"

namespace landsim::orchestrator {

int trim_report(const std::string& aircraft_file, const std::string& config, double airspeed, double path_deg,
                double height, const std::string& modes_csv) {
  const auto ac = sim::load_aircraft(aircraft_file);
  const auto& cfg = ac.configuration(config);
  airframe::TrimRequest req;
  req.airspeed = airspeed;
  req.flight_path = path_deg * units::kDeg;
  req.height = height;
  const auto t = airframe::trim(ac, cfg, req);
  const double deg = units::kDeg;
  std::cout << ac.name << " (" << config << ") at " << airspeed << " m/s, flight path " << path_deg << " deg, h "
            << height << " m\n"
            << "  alpha " << t.alpha / deg << " deg, CL " << t.lift_coefficient << ", CD " << t.drag_coefficient
            << ", pitch " << t.x[kTheta] / deg << " deg\n"
            << "  throttle " << t.u[kThrottle] << ", elevator " << t.u[kElevator] / deg << " deg\n";
  const auto m = airframe::modes(airframe::jacobians(t.x, t.u, req.environment, ac, cfg));
  for (const auto* mode : {&m.short_period, &m.phugoid, &m.dutch_roll}) {
    std::cout << "  " << mode->name << ": omega_n " << mode->natural_frequency() << " rad/s, zeta "
              << mode->damping_ratio() << "\n";
  }
  for (const auto* mode : {&m.roll, &m.spiral})
    std::cout << "  " << mode->name << ": eigenvalue " << mode->eigenvalue.real() << " 1/s\n";
  if (!modes_csv.empty()) {
    std::ofstream csv(modes_csv);
    csv.precision(17);
    csv << "block,real,imag\n";
    for (const auto& e : m.longitudinal) csv << "longitudinal," << e.real() << "," << e.imag() << "\n";
    for (const auto& e : m.lateral) csv << "lateral," << e.real() << "," << e.imag() << "\n";
  }
  return 0;
}

}  // namespace landsim::orchestrator
