#pragma once
// The start of every flight test of the designed loops: the shipped B747 trimmed as asked, the autopilot designed
// from its linearization there (libs/control/aircraft_design), the plant at a 10 ms frame, the trim's ny; and the
// lateral flight on a bank command (BankFlight) with the roll extremes of docs/specification.md §7 (RollExtremes).
#include <algorithm>
#include <cmath>

#include "airframe/b747_fixture.hpp"
#include "landsim/airframe/plant.hpp"
#include "landsim/airframe/trim.hpp"
#include "landsim/control/aircraft_design.hpp"
#include "landsim/control/bank_flight.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/control/roll_channel.hpp"
#include "landsim/control/turn_coordination.hpp"

struct DesignedFlight {
  static constexpr double kFrame = 0.01;
  const landsim::airframe::Aircraft& ac;
  const landsim::airframe::Configuration& cfg;
  landsim::airframe::TrimResult trim;
  landsim::control::AutopilotDesign design;
  landsim::airframe::Plant plant;
  landsim::airframe::Environment env;  // the trim's wind
  double ny_trim;

  DesignedFlight(const char* config, const landsim::airframe::TrimRequest& req)
      : ac(b747()),
        cfg(ac.configuration(config)),
        trim(landsim::airframe::trim(ac, cfg, req)),
        design(landsim::control::design_autopilot(landsim::airframe::jacobians(trim.x, trim.u, req.environment, ac, cfg),
                                                  trim.x)),
        plant(ac, cfg, {}, kFrame),
        env(req.environment),
        ny_trim(landsim::airframe::evaluate<double>(trim.x, trim.u, env, ac, cfg).normal_load_factor) {}

  // The right-hand side's outputs at (x, u): ny, α, airspeed, ẋ.
  landsim::airframe::Evaluation<double> evaluate(const landsim::State& x, const landsim::Controls& u) const {
    return landsim::airframe::evaluate<double>(x, u, env, ac, cfg);
  }
};

// Flying a bank command (docs/specification.md §6, §7): the holds keep the height and the airspeed and damp the yaw,
// the [R] roll channel flies the bank within the roll limits, the rudder takes the sideslip out of the turn
// (turn_coordination). The library's BankFlight for a designed flight: controls from the state and the right-hand
// side's outputs.
class BankFlight {
 public:
  BankFlight(const DesignedFlight& f, double height, double airspeed)
      : flight_(f.design.roll, f.trim.u, height, airspeed, DesignedFlight::kFrame) {}

  landsim::Controls controls(const landsim::State& x, const landsim::airframe::Evaluation<double>& e,
                             double bank_command) {
    return flight_.controls({x, e.airspeed, e.alpha_fuselage, e.xdot[landsim::kYg]}, e.beta, bank_command);
  }

 private:
  landsim::control::BankFlight flight_;
};

// The largest |γ|, |ωx| and |ω̇x| of a flight (docs/specification.md §7's limits), one frame at a time.
struct RollExtremes {
  double max_bank = 0, max_roll_rate = 0, max_roll_acc = 0;
  void add(const landsim::State& x) {
    max_bank = std::max(max_bank, std::abs(x[landsim::kGamma]));
    max_roll_rate = std::max(max_roll_rate, std::abs(x[landsim::kWx]));
    if (started_) max_roll_acc = std::max(max_roll_acc, std::abs(x[landsim::kWx] - prev_rate_) / DesignedFlight::kFrame);
    prev_rate_ = x[landsim::kWx];
    started_ = true;
  }

 private:
  double prev_rate_ = 0;
  bool started_ = false;
};
