#include "landsim/sim/automatic_controls.hpp"

#include <cmath>

#include "landsim/airframe/air_relative.hpp"
#include "landsim/airframe/jacobian.hpp"
#include "landsim/control/aircraft_design.hpp"
#include "landsim/control/bank_flight.hpp"
#include "landsim/control/holds.hpp"
#include "landsim/control/ship_line_guidance.hpp"
#include "landsim/core/units.hpp"
#include "landsim/sim/deck_landing.hpp"
#include "landsim/sim/vehicle_step.hpp"

namespace landsim::sim {

// One automatic mode: the controls of step k from its inputs (and, for the autoland, its mode and transitions).
class AutomaticMode {
 public:
  virtual ~AutomaticMode() = default;
  virtual Controls step(const ControlInputs& in) = 0;
  virtual std::optional<control::AutolandMode> mode() const { return std::nullopt; }
  virtual std::vector<control::ModeChange> take_mode_changes() { return {}; }
};

namespace {

// What the loops are designed from, at step 0: the state and the trim controls the plant started with, in the air
// the aircraft was trimmed in (the atmosphere's at its position, t = 0), still air for a given state.
struct StartOfFlight {
  State x0;
  Controls u0;
  airframe::Environment air;
};

StartOfFlight start_of_flight(const Scenario& s, const Vehicle& v, const ControlInputs& first) {
  StartOfFlight f{first.x, first.flown, {}};
  f.air.density = s.atmosphere.density_model;
  if (v.trim) f.air.wind = first.air.wind;
  return f;
}

control::AutopilotDesign design_at(const Scenario& s, const Vehicle& v, const StartOfFlight& f) {
  return control::design_autopilot(airframe::jacobians(f.x0, f.u0, f.air, s.aircraft, s.config(v), s.model), f.x0);
}

// The autoland as the scenario sets it, with an anthropocentric vehicle's desired trajectory (docs/specification.md
// §13).
struct AutolandPlan {
  control::AutopilotDesign design;
  control::AutolandSettings settings;
  double ny_trim;  // the load-factor reference, where the aircraft is in level flight
};

AutolandPlan autoland_plan(const Scenario& s, const Vehicle& v, const StartOfFlight& f,
                           const DesiredTrajectorySolver& desired) {
  AutolandPlan p{design_at(s, v, f), *v.autoland, 0.0};
  p.ny_trim = airframe::evaluate<double>(f.x0, f.u0, f.air, s.aircraft, s.config(v), s.model).normal_load_factor;
  if (v.anthropocentric) {
    if (!desired) throw std::invalid_argument(v.name + ": an anthropocentric autoland needs its desired trajectory solved");
    const control::DesiredTrajectory d = desired(v);
    p.settings.flare = d.flare;
    p.settings.flare_path = d.flare_path;
    if (!v.lands_on_deck()) p.settings.capture = d.capture;
  }
  p.settings.on_localizer = v.lands_on_deck();
  return p;
}

class OpenLoop final : public AutomaticMode {
 public:
  explicit OpenLoop(const Controls& trim) : trim_(trim) {}
  Controls step(const ControlInputs&) override { return trim_; }

 private:
  Controls trim_;
};

class HoldsFlight final : public AutomaticMode {  // docs/autopilot-holds.md
 public:
  HoldsFlight(const Scenario& s, const Vehicle& v, const StartOfFlight& f)
      : holds_(*v.autopilot, control::HoldGains{}, control::Authority{}, f.u0, s.frame) {}
  Controls step(const ControlInputs& in) override {
    const auto a = airframe::air_relative<double>(in.x, in.air.wind);
    control::Measurement m;
    m.x = in.x;
    m.airspeed = a.airspeed;
    m.alpha = a.alpha_fuselage;
    m.climb_rate = a.body_to_earth.row(1).dot(in.x.head<3>());
    return holds_.step(m);
  }

 private:
  control::Holds holds_;
};

class RunwayAutoland final : public AutomaticMode {  // docs/specification.md §5–§7
 public:
  RunwayAutoland(const Scenario& s, const Vehicle& v, const StartOfFlight& f, const AutolandPlan& p)
      : s_(s), v_(v), autoland_(p.design, p.settings, f.u0, p.ny_trim, s.frame) {}
  Controls step(const ControlInputs& in) override { return autoland_.step(measure(s_, v_, in)); }
  std::optional<control::AutolandMode> mode() const override { return autoland_.mode(); }
  std::vector<control::ModeChange> take_mode_changes() override { return autoland_.take_mode_changes(); }

 private:
  const Scenario& s_;
  const Vehicle& v_;
  control::Autoland autoland_;
};

// docs/specification.md §14: level flight onto the moving line by the minimum-time bank program, from the ship's topic.
class ShipLineApproach : public AutomaticMode {
 public:
  ShipLineApproach(const Scenario& s, const Vehicle& v, const StartOfFlight& f, const control::RollRatePlant& roll)
      : s_(s), v_(v),
        bank_flight_(roll, f.u0, v.ship_approach->altitude, v.ship_approach->airspeed, s.frame),
        line_(params(*v.ship_approach)) {}
  Controls step(const ControlInputs& in) override {
    const control::AutolandMeasurement m = measure(s_, v_, in);
    return on_bank(in, m, bank_command(in, m));
  }

 protected:
  // Level flight on the bank command.
  Controls on_bank(const ControlInputs& in, const control::AutolandMeasurement& m, double bank) {
    return bank_flight_.controls({in.x, m.airspeed, m.alpha, m.ground_velocity.y()}, m.beta, bank);
  }
  // Advances the program one step: its bank command.
  double bank_command(const ControlInputs& in, const control::AutolandMeasurement& m) {
    if (!in.ship) throw std::runtime_error(v_.name + ": the ship approach needs the ship's state (ship_state)");
    const control::HorizontalMotion motion{{in.x[kXg], in.x[kZg]}, {m.ground_velocity.x(), m.ground_velocity.z()}};
    return line_.bank_command(in.t, motion, *in.ship, {in.air.wind.x(), in.air.wind.z()});
  }
  const Scenario& s_;
  const Vehicle& v_;
  control::BankFlight bank_flight_;
  control::ShipLineGuidance line_;

 private:
  static control::ShipLineGuidanceParams params(const sim::ShipApproach& a) {
    control::ShipLineGuidanceParams p;
    p.bank_limit = a.bank_limit;
    p.along_limit = a.along_limit;
    return p;
  }
};

// The landing on the moving deck (docs/ship-landing.md): the ship approach until the line is reached with the wings
// level, then the autoland in the deck's axes, handed over bumplessly.
class DeckLanding final : public ShipLineApproach {
 public:
  DeckLanding(const Scenario& s, const Vehicle& v, const StartOfFlight& f, AutolandPlan plan)
      : ShipLineApproach(s, v, f, plan.design.roll), plan_(std::move(plan)), u0_(f.u0) {}
  Controls step(const ControlInputs& in) override {
    const control::AutolandMeasurement world = measure(s_, v_, in);
    bool handover = false;
    if (!autoland_) {
      const double bank = bank_command(in, world);
      handover = line_.mode() == control::ShipLineMode::kTracking && std::abs(in.x[kGamma]) < kHandoverBank &&
                 std::abs(in.x[kWx]) < kHandoverRollRate;
      if (!handover) return on_bank(in, world, bank);
      // On the line, wings level: the autoland's bank law is the ship guidance's tracking law and it goes on with the
      // roll channel flown; its pitch loop and autothrottle start from their trim, aligned to the controls flown.
      autoland_.emplace(plan_.design, plan_.settings, u0_, plan_.ny_trim, s_.frame);
      autoland_->continue_roll(bank_flight_.roll_channel());
    }
    Controls u = autoland_->step(in_deck_axes(world, *in.ship));
    if (handover) autoland_->align(in.flown, u);
    return u;
  }
  std::optional<control::AutolandMode> mode() const override {
    return autoland_ ? std::optional(autoland_->mode()) : std::nullopt;
  }
  std::vector<control::ModeChange> take_mode_changes() override {
    return autoland_ ? autoland_->take_mode_changes() : std::vector<control::ModeChange>{};
  }

 private:
  static constexpr double kHandoverBank = 2.0 * units::kDeg, kHandoverRollRate = 0.5 * units::kDeg;
  AutolandPlan plan_;
  Controls u0_;
  std::optional<control::Autoland> autoland_;
};

std::unique_ptr<AutomaticMode> mode_for(const Scenario& s, const Vehicle& v, const ControlInputs& first,
                                        const DesiredTrajectorySolver& desired) {
  const StartOfFlight f = start_of_flight(s, v, first);
  if (v.lands_on_deck()) return std::make_unique<DeckLanding>(s, v, f, autoland_plan(s, v, f, desired));
  if (v.ship_approach) return std::make_unique<ShipLineApproach>(s, v, f, design_at(s, v, f).roll);
  if (v.autoland) return std::make_unique<RunwayAutoland>(s, v, f, autoland_plan(s, v, f, desired));
  if (v.autopilot) return std::make_unique<HoldsFlight>(s, v, f);
  return std::make_unique<OpenLoop>(f.u0);
}

}  // namespace

AutomaticControls::AutomaticControls(const Scenario& s, const Vehicle& v, DesiredTrajectorySolver desired)
    : s_(s), v_(v), desired_(std::move(desired)) {}
AutomaticControls::~AutomaticControls() = default;
AutomaticControls::AutomaticControls(AutomaticControls&&) noexcept = default;

Controls AutomaticControls::step(const ControlInputs& in) {
  if (!mode_) {
    flown_vehicle_ = std::make_unique<const Vehicle>(as_flown(v_, in));
    mode_ = mode_for(s_, *flown_vehicle_, in, desired_);
  }
  return mode_->step(in) + v_.script.at(in.t);
}

std::optional<control::AutolandMode> AutomaticControls::mode() const { return mode_ ? mode_->mode() : std::nullopt; }

std::vector<control::ModeChange> AutomaticControls::take_mode_changes() {
  return mode_ ? mode_->take_mode_changes() : std::vector<control::ModeChange>{};
}

}  // namespace landsim::sim
