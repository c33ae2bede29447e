// docs/specification.md §14 (last item), [S] (1)–(6), (14), (28), (29): the minimum-time bank program flown against the
// moving line.
#include "landsim/control/ship_line_guidance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "landsim/control/lateral_guidance.hpp"
#include "landsim/ship/deck_axes.hpp"

namespace landsim::control {

namespace {

// A world (Xg, Zg) vector's azimuth in the sense of [S] (28), (29): from Xg towards Zg (clockwise seen from above,
// Yg up), i.e. −ψ of docs/specification.md §0. Taking Xg as north and Zg as east, it is the seed's azimuth.
double azimuth(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// The segment to command `elapsed` seconds into the plan: the last one whose start, less the lead of the bank change
// into it from the segment commanded before it, has come (segment_count: the roll-out at the end). A free leg
// shorter than its leads is skipped, and the lead into the next turn is then that of the whole reversal.
int commanded_segment(const guidance::BankProgram& program, double time_scale, double elapsed, double bank_limit,
                      const ShipLineGuidanceParams& p) {
  int commanded = 0, from = program.segments[0].bank_sign;
  for (int i = 1; i <= program.segment_count; ++i) {
    const int to = i < program.segment_count ? program.segments[i].bank_sign : 0;
    const double start = program.points[i].tau * time_scale;
    if (elapsed >= start - bank_change_lead(std::abs(to - from) * bank_limit, p)) commanded = i, from = to;
  }
  return commanded;
}

}  // namespace

LineRelativeState relative_to_line(const HorizontalMotion& aircraft, const ship::ShipState& ship,
                                   const Eigen::Vector2d& wind) {
  // The line's unit vectors in (Xg, Zg): along the approach heading ψ_L and to its right (the deck's axes).
  const ship::LineAxes axes = ship::line_axes(ship.approach_heading);
  const Eigen::Vector2d along(axes.along.x(), axes.along.z()), right(axes.right.x(), axes.right.z());
  const Eigen::Vector2d ship_position(ship.touchdown_point.x(), ship.touchdown_point.z());
  const Eigen::Vector2d ship_velocity(ship.velocity.x(), ship.velocity.z());
  const Eigen::Vector2d offset = aircraft.position - ship_position;
  const Eigen::Vector2d relative_velocity = aircraft.ground_velocity - ship_velocity;
  const Eigen::Vector2d air_velocity = aircraft.ground_velocity - wind;

  LineRelativeState r;
  r.along = offset.dot(along);
  r.lateral = offset.dot(right);
  r.along_rate = relative_velocity.dot(along);
  r.lateral_rate = relative_velocity.dot(right);
  r.heading = std::atan2(air_velocity.dot(right), air_velocity.dot(along));
  r.airspeed = air_velocity.norm();
  // (28), (29): the ship's ground velocity and the wind resolved on the line of azimuth A_П.
  r.on_line = guidance::line_conditions(azimuth(along), ship_velocity.norm(), azimuth(ship_velocity), wind.norm(),
                                        azimuth(wind));
  // (3): the air heading on the line at this airspeed.
  r.line_heading = guidance::flight_for_airspeed(r.airspeed, r.on_line).heading;
  return r;
}

guidance::GuidanceProblem ship_line_problem(const LineRelativeState& r, double bank_limit, double along_limit) {
  guidance::GuidanceProblem p;
  p.lateral_offset = r.lateral;
  p.heading = r.heading;
  p.along_offset = r.along;
  p.airspeed = r.airspeed;
  p.on_line = r.on_line;
  p.bank_limit = bank_limit;
  p.along_limit = along_limit;
  return p;
}

double bank_change_lead(double bank_change, const ShipLineGuidanceParams& p) {
  const double w = p.max_roll_rate, a = p.max_roll_acceleration;
  // Accelerate, cruise at the rate limit, brake; or a triangle in rate when the change is too small to reach it.
  const double transition = bank_change >= w * w / a ? bank_change / w + w / a : 2.0 * std::sqrt(bank_change / a);
  return 0.5 * transition + p.roll_lag;
}

// The heading change of the final turn of sign ±1 onto ψ_П + 2πn, the nearest in the turn's direction.
double final_turn_angle(const guidance::NormalisedProblem& now, int bank_sign) {
  double turn = guidance::wrapped_heading(now.line_heading - now.start.psi);
  if (bank_sign * turn < 0) turn += bank_sign * 2 * std::numbers::pi;
  return turn;
}

double final_turn_rate(const guidance::NormalisedProblem& now, int bank_sign) {
  const double turn = final_turn_angle(now, bank_sign);
  guidance::LateralModel unit = now.model;  // (18) at tg γ = 1: the lateral change scales as 1/tg γ
  unit.turn_rate = 1.0;
  return -guidance::turn_lateral_change(now.start.psi, now.start.psi + turn, bank_sign, unit) / now.start.z;
}

ShipLineGuidance::ShipLineGuidance(ShipLineGuidanceParams p) : p_(p) {}

double ShipLineGuidance::bank_command(double t, const HorizontalMotion& aircraft, const ship::ShipState& ship,
                                      const Eigen::Vector2d& wind) {
  const LineRelativeState r = relative_to_line(aircraft, ship, wind);
  const double linear = line_capture_bank(r.lateral, r.lateral_rate, r.along_rate,
                                          std::hypot(r.along_rate, r.lateral_rate), p_.capture_frequency,
                                          p_.capture_damping, p_.bank_limit);
  const auto hand_over = [&] {
    mode_ = ShipLineMode::kTracking;
    handover_time_ = t;
    return linear;
  };
  if (mode_ == ShipLineMode::kTracking) return linear;

  // The final turn, closed loop: the bank that ends the turn on the line from here, (18), within γ0; the roll-out
  // (the hand-over) when due. Back to the program when no turn within γ0 reaches the line any more.
  const auto final_turn = [&](int sign) -> std::optional<double> {
    const guidance::NormalisedProblem now = guidance::normalise(ship_line_problem(r, p_.bank_limit));
    const double rate = final_turn_rate(now, sign);
    if (!(rate > 0 && rate <= std::tan(p_.bank_limit))) return std::nullopt;
    const double bank = std::atan(rate);
    const double time_to_go = std::abs(final_turn_angle(now, sign)) / rate * now_time_scale(r);
    if (time_to_go <= bank_change_lead(bank, p_)) return hand_over();
    mode_ = ShipLineMode::kFinalTurn;
    final_sign_ = sign;
    return sign * bank;
  };
  if (mode_ == ShipLineMode::kFinalTurn) {
    if (const auto bank = final_turn(final_sign_)) return *bank;
    mode_ = ShipLineMode::kProgram;
    last_plan_.reset();
  }

  const double plan_bank = p_.bank_limit - p_.plan_margin;
  // Re-plan from the current state: the program of [S] is the minimum-time one from wherever the aircraft is now.
  // A plan that reverses the turn in progress only replaces one that does not reverse it soon when it is faster by
  // `replan_hysteresis`: near a tie between turning either way the choice would otherwise flip from plan to plan.
  if (!last_plan_ || t - *last_plan_ >= p_.replan_period - 1e-9) {
    const guidance::GuidanceProblem problem = ship_line_problem(r, plan_bank, p_.along_limit);
    const guidance::BankProgram program = guidance::min_time_program(problem);
    bool accept = !last_plan_ || !program_.found || program.segment_count == 0;
    if (!accept) {
      const double old_scale = guidance::normalisation(problem_).time_scale(), elapsed = t - plan_time_;
      const int old_segment = commanded_segment(program_, old_scale, elapsed, plan_bank, p_);
      const int old_sign = old_segment < program_.segment_count ? program_.segments[old_segment].bank_sign : 0;
      const bool reverses = old_sign != 0 && program.segments[0].bank_sign == -old_sign;
      const bool old_reverses_soon =
          commanded_segment(program_, old_scale, elapsed + p_.replan_period + p_.roll_lag, plan_bank, p_) != old_segment;
      const double old_remaining = program_.total_time * old_scale - elapsed;
      accept = !reverses || old_reverses_soon ||
               program.total_time * guidance::normalisation(problem).time_scale() < old_remaining - p_.replan_hysteresis;
    }
    last_plan_ = t;
    if (accept) problem_ = problem, program_ = program, plan_time_ = t;
  }
  const int segment =
      commanded_segment(program_, guidance::normalisation(problem_).time_scale(), t - plan_time_, plan_bank, p_);
  if (!program_.found || segment == program_.segment_count) return hand_over();  // the roll-out is due
  const int sign = program_.segments[segment].bank_sign;
  if (segment == program_.segment_count - 1 && sign != 0) {  // the final turn has come
    if (const auto bank = final_turn(sign)) return *bank;
  }
  return sign * plan_bank;  // (14): ±γ0 or a free leg
}

double ShipLineGuidance::now_time_scale(const LineRelativeState& r) const {
  return guidance::Normalisation{r.airspeed, kGravity}.time_scale();
}

}  // namespace landsim::control
