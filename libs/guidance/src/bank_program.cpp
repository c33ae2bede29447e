// docs/specification.md §14: the bank program and its characteristic points ([S] §2.2–§2.5).
#include "landsim/guidance/bank_program.hpp"

#include <cmath>
#include <numbers>

namespace landsim::guidance {

namespace {
constexpr double kNegligible = 1e-12;  // a segment this short (normalised time) is no segment
}

double wrapped_heading(double psi) {
  const double two_pi = 2 * std::numbers::pi;
  double w = std::fmod(psi, two_pi);
  if (w > std::numbers::pi) w -= two_pi;
  if (w <= -std::numbers::pi) w += two_pi;
  return w;
}

BankProgram make_program(const LineState& start, const std::array<Segment, 3>& legs, int count, const LateralModel& m,
                         double along_limit) {
  BankProgram p;
  p.found = true;
  for (int i = 0; i < count; ++i) {
    const Segment& s = legs[i];
    if (s.duration <= kNegligible) continue;
    if (p.segment_count > 0 && p.segments[p.segment_count - 1].bank_sign == s.bank_sign)
      p.segments[p.segment_count - 1].duration += s.duration;  // two neighbours of one sign are one segment
    else
      p.segments[p.segment_count++] = s;
  }
  p.points[0] = {0.0, start};
  for (int i = 0; i < p.segment_count; ++i) {
    const Segment& s = p.segments[i];
    p.points[i + 1] = {p.points[i].tau + s.duration, leg(p.points[i].state, s.bank_sign, s.duration, m)};
  }
  p.total_time = p.points[p.segment_count].tau;
  p.along_displacement = p.points[p.segment_count].state.x;
  p.meets_along_limit = p.along_displacement <= along_limit;
  return p;
}

std::string BankProgram::structure() const {
  std::string s = "{";
  for (int i = 0; i < segment_count; ++i) {
    if (i > 0) s += ", ";
    s += segments[i].bank_sign > 0 ? "+1" : segments[i].bank_sign < 0 ? "-1" : "0";
  }
  return s + "}";
}

std::string BankProgram::region() const {
  std::string s = "Omega";
  for (int i = 0; i < segment_count; ++i) s += segments[i].bank_sign > 0 ? "+" : segments[i].bank_sign < 0 ? "-" : "0";
  return s;
}

int BankProgram::bank_sign_at(double tau) const {
  for (int i = 0; i < segment_count; ++i)
    if (tau < points[i + 1].tau) return segments[i].bank_sign;
  return 0;
}

std::array<double, BankProgram::kMaxSegments - 1> BankProgram::switching_times() const {
  std::array<double, kMaxSegments - 1> t{};
  for (int i = 0; i + 1 < segment_count; ++i) t[i] = points[i + 1].tau;
  return t;
}

}  // namespace landsim::guidance
