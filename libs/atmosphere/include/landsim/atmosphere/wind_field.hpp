#pragma once
// The world's wind (docs/specification.md §2): mean wind (constant, optionally sheared) + Dryden turbulence + 1 − cos
// gusts, as a pure function of position and time, so every vehicle of a shared world sees the same field.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "landsim/atmosphere/density.hpp"
#include "landsim/atmosphere/dryden.hpp"
#include "landsim/atmosphere/gust.hpp"
#include "landsim/atmosphere/mean_wind.hpp"

namespace landsim::atmosphere {

class WindField {
 public:
  WindField() = default;
  WindField(MeanWind mean, std::optional<DrydenField> turbulence, std::vector<Gust> gusts);

  // Wind velocity, runway axes (X, Y up, Z), m/s, at a position (runway axes, m) and time (s).
  Eigen::Vector3d at(const Eigen::Vector3d& position, double t) const;
  const std::optional<DrydenField>& turbulence() const { return turbulence_; }

 private:
  MeanWind mean_;
  std::optional<DrydenField> turbulence_;
  std::vector<Gust> gusts_;
};

// What the atmosphere hands a vehicle per step (docs/specification.md §2, docs/architecture.md "Processes and data
// flow" step 2).
struct AirData {
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();
  double density = 0;
};

struct Atmosphere {
  DensityModel density_model = DensityModel::kSeedLaw;
  WindField wind;

  AirData at(const Eigen::Vector3d& position, double t) const {
    return {wind.at(position, t), density(density_model, position.y())};
  }
};

}  // namespace landsim::atmosphere
