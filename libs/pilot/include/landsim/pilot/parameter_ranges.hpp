#pragma once
// docs/specification.md §9 ([A] §3): the ranges a pilot's parameters may take, per task, and their check. From the
// seed: T1 = 0.01…0.5 s, T_D = 0.1…5 s (glideslope and flare), K_y = 0.075…3.0 (flare). Our choices where the seed is
// silent (docs/pilot.md): τ = 0…1 s; K_stab > 0 (positive is the stabilising sign with the elevator positive trailing
// edge down); the lateral pilot's lead up to 10 s (bank → Z is a double integrator: the loop needs T1 > T_D).
#include <limits>
#include <string_view>

#include "landsim/core/units.hpp"
#include "landsim/pilot/compensatory_pilot.hpp"

namespace landsim::pilot {

struct Range {
  double min;
  double max;
};

struct ParameterRanges {
  Range td;    // s
  Range t1;    // s
  Range tau;   // s
  Range gain;  // the gain must also be > 0 (a sign error is caught even where min is 0)
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

inline constexpr ParameterRanges kGlideslopeRanges{{0.1, 5.0}, {0.01, 0.5}, {0.0, 1.0}, {0.0, kUnbounded}};
// K_y: the seed's 0.075…3.0 read as degrees of elevator per metre (docs/pilot-landing.md: in rad/m even the low end
// pitches the 747 to the angle-of-attack limit in the flare), held here in rad/m.
inline constexpr ParameterRanges kFlareRanges{{0.1, 5.0}, {0.01, 0.5}, {0.0, 1.0}, {0.075 * units::kDeg, 3.0 * units::kDeg}};
inline constexpr ParameterRanges kLateralRanges{{0.1, 5.0}, {0.01, 10.0}, {0.0, 1.0}, {0.0, kUnbounded}};

// Throws std::invalid_argument naming the task, the parameter, its value and its range, e.g.
// "glideslope pilot: T1 = 0.7 s is outside 0.01…0.5 s (docs/specification.md §9)".
void validate(const CompensatoryParameters& p, const ParameterRanges& r, std::string_view task);
// validate, then p: for constructors' initialiser lists.
const CompensatoryParameters& validated(const CompensatoryParameters& p, const ParameterRanges& r,
                                        std::string_view task);
// The same check without the throw.
bool within(const CompensatoryParameters& p, const ParameterRanges& r);

}  // namespace landsim::pilot
