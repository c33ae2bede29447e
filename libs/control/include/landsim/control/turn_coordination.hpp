#pragma once
// Turn coordination (docs/specification.md §7's turns): the rudder takes the sideslip out of a turn — δH = δH_damper −
// k_β β — within the autopilot's rudder authority about the trim. Without it the B747's adverse yaw and the yaw damping
// of the turn build sideslip and the dihedral effect mβx holds the roll rate near 1°/s at full aileron
// (docs/autopilot-design.md, "Localizer capture").
#include "landsim/control/holds.hpp"

namespace landsim::control {

// The autopilot's k_β (issue 17): with 2 rad/rad the roll-in at landing flaps and 140 kt still built 2.2° of sideslip
// and the roll rate at full aileron fell to 2.5°/s — 14 s to 30° of bank, and the captures from 10 km overshot 0.1 DDM;
// with 10 the sideslip stays under 1° and the roll rate near 4.3°/s, and the lateral loop's Dutch roll keeps
// ζ 0.21, ζωn 0.32 1/s (docs/autopilot-design.md, "The roll-in at landing flaps").
inline constexpr double kTurnCoordination = 10.0;

// rudder: the yaw damper's δH; sideslip β rad; k_sideslip rad/rad.
double coordinated_rudder(double rudder, double sideslip, double trim_rudder, double k_sideslip = kTurnCoordination,
                          const Authority& authority = {});

}  // namespace landsim::control
