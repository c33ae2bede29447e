#pragma once
// docs/specification.md §14 (last item), [S] §1–§3, Fig. 7: the aircraft flown onto the moving ship's final-approach
// line (ПП) by the minimum-time bank program of libs/guidance. From the aircraft's horizontal motion, the ship's state
// (docs/specification.md §4) and the wind, the problem of [S] is formed on the line's axes — the offset Z and air
// heading ψ relative to the line, the ship and the wind resolved on it by (28), (29) — and `guidance::min_time_program`
// answers with ±γ0 / 0 segments (14). The program assumes the bank jumps; the roll channel (docs/specification.md §6,
// §7) needs seconds for it, and a turn at γ0 changes the heading by 7°/s at 80 m/s. So each change of bank is commanded
// early by a lead: half the time the roll reference needs for it within the roll-rate and roll-acceleration limits (the
// bank's transition is nearly antisymmetric about its mid-point, so its heading change equals that of a jump at the
// mid-point) plus the roll channel's lag behind its reference. The closed loop re-plans from the current state every
// `replan_period`, so what the lead leaves over — the transition's asymmetry, the sideslip and the airspeed excursions
// of the real airframe — is corrected as it builds up (a new plan that reverses the turn in progress must be
// `replan_hysteresis` faster, or near-ties between turning either way round flip from plan to plan). To leave room for
// that correction the program is planned at γ0 − `plan_margin`, and the final turn onto the line is flown closed loop:
// each frame, the bank of the one constant-bank turn that ends on the line (18), within ±γ0. When the roll-out from
// that turn is due (the lead again), the line-tracking law of lateral_guidance (`line_capture_bank`) takes over for
// good: it settles on the line without the chattering a re-planned bang-bang program would give at the end.
//
// Axes: world (landing) axes of docs/specification.md §0, ψ positive nose left; the line's axes of [S]: X along the
//   line (towards the
// touchdown point), Z to its right, headings relative to the line positive to the right; the bank γ positive right
// wing down, which turns the aircraft right, so the program's sign s gives γ = s·γ0.
#include <Eigen/Core>
#include <limits>
#include <optional>

#include "landsim/core/units.hpp"
#include "landsim/guidance/approach_line.hpp"
#include "landsim/guidance/bank_program.hpp"
#include "landsim/guidance/min_time_guidance.hpp"
#include "landsim/ship/ship.hpp"

namespace landsim::control {

// The aircraft's horizontal motion, world axes (Xg, Zg).
struct HorizontalMotion {
  Eigen::Vector2d position;         // m
  Eigen::Vector2d ground_velocity;  // m/s
};

// The aircraft relative to the moving line, [S] (4) in physical units.
struct LineRelativeState {
  double along = 0;         // X, m: along the line from the touchdown point (negative before it)
  double lateral = 0;       // Z, m: right of the line positive
  double along_rate = 0;    // Ẋ relative to the ship, m/s
  double lateral_rate = 0;  // Ż relative to the ship, m/s
  double heading = 0;       // ψ, rad: the air velocity's heading relative to the line, right positive
  double airspeed = 0;      // V, m/s: the horizontal air velocity
  double line_heading = 0;  // ψ_П of (3) at this V: the air heading that holds the line
  guidance::LineConditions on_line;  // (28), (29)
};

// wind: its horizontal world components (Xg, Zg), m/s, where it blows to.
LineRelativeState relative_to_line(const HorizontalMotion& aircraft, const ship::ShipState& ship,
                                   const Eigen::Vector2d& wind);

// (18) solved for the bank: the one turn of sign ±1 from the normalised state onto the line (z = 0, ψ_П + 2πn, the
// nearest in the turn's direction) needs tg γ = the result; ≤ 0 when no turn that way reaches the line.
double final_turn_rate(const guidance::NormalisedProblem& now, int bank_sign);

// The problem of [S] from the relative state (X0 = the current along offset), for the bank limit γ0.
guidance::GuidanceProblem ship_line_problem(const LineRelativeState& r, double bank_limit,
                                            double along_limit = std::numeric_limits<double>::infinity());

struct ShipLineGuidanceParams {
  double bank_limit = 30.0 * units::kDeg;  // γ0: docs/specification.md §7 above 100 m (the seed's examples use 35°)
  double plan_margin = 5.0 * units::kDeg;  // the program is planned at γ0 − plan_margin
  double replan_period = 1.0;              // s
  double max_roll_rate = 6.0 * units::kDeg;          // rad/s: the roll reference's limits (docs/specification.md §7, RollLimits)
  double max_roll_acceleration = 3.0 * units::kDeg;  // rad/s²
  double replan_hysteresis = 5.0;          // s: a plan reversing the turn must be this much faster
  double roll_lag = 3.5;                   // s: the roll channel's bank behind its reference (B747, docs/guidance.md)
  double along_limit = std::numeric_limits<double>::infinity();  // X_r of (13), m
  double capture_frequency = 0.12;         // ω of the line-tracking law, rad/s (lateral_guidance)
  double capture_damping = 0.9;            // ζ
};

// The lead (s) with which a change of bank by `bank_change` (rad) is commanded: half the roll reference's transition
// time within the rate and acceleration limits, plus the roll lag.
double bank_change_lead(double bank_change, const ShipLineGuidanceParams& p);

enum class ShipLineMode { kProgram, kFinalTurn, kTracking };

class ShipLineGuidance {
 public:
  explicit ShipLineGuidance(ShipLineGuidanceParams p = {});

  // The bank command (rad) at time t (s).
  double bank_command(double t, const HorizontalMotion& aircraft, const ship::ShipState& ship,
                      const Eigen::Vector2d& wind);

  ShipLineMode mode() const { return mode_; }
  // The latest plan, the time it was made and its problem (its Normalisation gives the time scale).
  const guidance::BankProgram& program() const { return program_; }
  const guidance::GuidanceProblem& problem() const { return problem_; }
  double plan_time() const { return plan_time_; }
  std::optional<double> handover_time() const { return handover_time_; }

 private:
  ShipLineGuidanceParams p_;
  ShipLineMode mode_ = ShipLineMode::kProgram;
  guidance::BankProgram program_;
  guidance::GuidanceProblem problem_;
  std::optional<double> last_plan_;
  double plan_time_ = 0;
  std::optional<double> handover_time_;
  int final_sign_ = 0;
  double now_time_scale(const LineRelativeState& r) const;
};

}  // namespace landsim::control
