#pragma once
// One vehicle's plant step (docs/architecture.md "Processes and data flow", step 4): from state x_k, controls u_k and
// the air data of step k (wind and density held over the frame), integrate one frame with ARKode ERKStep (RK4, fixed
// step) and stop inside the frame at touchdown (docs/specification.md §1). The in-process runner and the plant service
// call exactly this, in the same order.
#include <functional>
#include <memory>

#include "landsim/airframe/dynamics.hpp"
#include "landsim/atmosphere/wind_field.hpp"
#include "landsim/core/fixed_step_integrator.hpp"

namespace landsim::airframe {

struct PlantStep {
  State x;           // state at t
  double t;          // t_k + frame, or the touchdown time
  bool touchdown = false;
};

class Plant {
 public:
  Plant(const Aircraft& ac, const Configuration& cfg, ModelOptions opt, double frame,
        atmosphere::DensityModel density = atmosphere::DensityModel::kSeedLaw, bool stop_at_touchdown = true);

  // A run's frame: the atmosphere's AirData(i, k), wind and density held over the frame.
  PlantStep step(const State& x, const Controls& u, const atmosphere::AirData& air, double t);
  // A model's frame in a given wind, the density from the law of the height (trials, model tests).
  PlantStep step(const State& x, const Controls& u, const Eigen::Vector3d& wind, double t);
  double frame() const { return frame_; }
  // The ground under the aircraft (issue 17: a deck moving in a seaway): its height above Yg = 0 at a time under
  // the state's centre of mass; the touchdown is the main gear meeting it. Empty: the plane Yg = 0.
  using Ground = std::function<double(double t, const State& x)>;
  void set_ground(Ground ground) { ground_ = std::move(ground); }

 private:
  PlantStep integrate(const State& x, const Controls& u, const Eigen::Vector3d& wind, double t);
  const Aircraft& ac_;
  const Configuration& cfg_;
  ModelOptions opt_;
  double frame_;
  Environment env_;
  Controls u_ = Controls::Zero();
  std::unique_ptr<FixedStepIntegrator> integrator_;
  Ground ground_;
};

}  // namespace landsim::airframe
