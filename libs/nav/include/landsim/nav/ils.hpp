#pragma once
// docs/specification.md §3: the ILS as the autopilot sees it. Angular deviations from the localizer course and the
// glideslope ([A]: εr = arctg(Yg/Xg) − θгл, εk = arctg(Zg/Xg), with the range measured from each antenna), their
// difference in depth of modulation (DDM, РГМ) — linear inside the course sector, saturated outside — and the
// navigation Z coordinate of [Z] (the lateral offset from the runway axis). Landing axes of docs/specification.md §0:
// Xg along the runway (negative on the approach), Yg up, Zg to the right, origin at the aim point.
// The beams as received carry the ground station's misalignment (scenario key `ils:`, docs/scenario-file.md "ILS"):
// every deviation here is the received one; the true path (the published angle through the antenna, the runway
// axis) stays glideslope_height and Zg, for the evaluation.
#include <Eigen/Core>
#include <cmath>

#include "landsim/core/units.hpp"

namespace landsim::nav {

struct IlsGeometry {
  double glideslope_angle = 3.0 * units::kDeg;  // θгл, rad: the published (true) glide path angle
  // The misalignment of the beams as received (ICAO Annex 10 Vol. I 3.1.3.6, 3.1.5.1.2.2 tolerances), rad:
  double localizer_offset = 0.0;   // the received course turned to the right about the localizer antenna
  double glideslope_offset = 0.0;  // the received path steeper than glideslope_angle (through the same antenna)
  double glideslope_x = 0.0;      // m, Xg of the glideslope antenna (abeam the aim point)
  double localizer_x = 3000.0;    // m, Xg of the localizer antenna (beyond the stop end; 0 gives [A]'s εk)
  // [Z]: ±2.4° of localizer deviation ↔ ±0.2 DDM, linear in between.
  double localizer_linear_zone = 2.4 * units::kDeg;  // rad
  double localizer_ddm_at_zone = 0.2;
  // ICAO Annex 10 Vol. I 3.1.5.6: 0.0875 DDM at 0.12 θгл above or below the path (docs/navigation.md).
  double glideslope_linear_zone = 0.12 * 3.0 * units::kDeg;  // rad
  double glideslope_ddm_at_zone = 0.0875;
};

struct IlsDeviation {
  double localizer;       // εk, rad, positive right of the received course (seen from the localizer antenna)
  double glideslope;      // εr, rad, positive above the received path (seen from the glideslope antenna)
  double localizer_ddm;   // positive right, saturated at ±localizer_ddm_at_zone outside the linear zone
  double glideslope_ddm;  // positive above, saturated likewise
  double z;               // m, the Z coordinate of [Z]: Zg from the received course (received_z)
};

// position = (Xg, Yg, Zg) of the ILS antenna on the aircraft.
IlsDeviation ils_deviation(const Eigen::Vector3d& position, const IlsGeometry& g = {});

// The height of the true glideslope (the published θгл through the glideslope antenna's abeam point) at Xg, m.
inline double glideslope_height(double x, const IlsGeometry& g = {}) { return (g.glideslope_x - x) * std::tan(g.glideslope_angle); }

// The glide path as received (zero εr): θгл + glideslope_offset through the same antenna; its height at Xg, m.
inline double received_glideslope_angle(const IlsGeometry& g) { return g.glideslope_angle + g.glideslope_offset; }
inline double received_glideslope_height(double x, const IlsGeometry& g) {
  return (g.glideslope_x - x) * std::tan(received_glideslope_angle(g));
}

// Z of [Z] from the received course (the line from the localizer antenna at localizer_offset) at (Xg, Zg), m, and its
// rate from the ground velocity (Ẋg, Żg): exactly Zg and Żg when the course is unbiased.
double received_z(double x, double z, const IlsGeometry& g);
double received_z_rate(double x_rate, double z_rate, const IlsGeometry& g);

// DDM of an angular deviation: linear, ddm_at_zone at the zone's edge, held at ±ddm_at_zone beyond.
double ddm(double deviation, double linear_zone, double ddm_at_zone);

}  // namespace landsim::nav
