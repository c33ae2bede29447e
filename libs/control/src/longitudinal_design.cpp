#include "landsim/control/longitudinal_design.hpp"

#include <cmath>
#include <stdexcept>

#include "landsim/stability/integral_square_error.hpp"

namespace landsim::control {

using stability::Polynomial;
using stability::TransferFunction;

NyGains astatic_ny_gains(double xi, double t) { return {8.0 / 9.0 * xi * xi, 2.0 * xi / (3.0 * t)}; }

NyGains reducible_ny_gains(double xi, double t, double xi_bar) {
  if (xi < 1.0) throw std::domain_error("the ny loop reduces exactly only for ξ ≥ 1 ([L] (15))");
  const double r = xi + std::sqrt(xi * xi - 1.0);
  return {r * r / (4.0 * xi_bar * xi_bar), r / (4.0 * xi_bar * xi_bar * t)};
}

double reduced_time_constant(double t, const NyGains& g) { return t / std::sqrt(g.k_delta); }
double reduced_damping(double t, const NyGains& g) { return std::sqrt(g.k_delta) / (2.0 * t * g.k_integral); }

double pitch_damper_gain(double xi, double t, double k_wz, double t_wz, double xi_d) {
  const double root = std::sqrt(t * t * xi_d * xi_d - 2.0 * xi * t * t_wz + t_wz * t_wz);
  return 2.0 * t * (t * xi_d * xi_d + xi_d * root - xi * t_wz) / (k_wz * t_wz * t_wz);
}

TransferFunction ny_loop(double xi, double t, const NyGains& g) {
  return {Polynomial{g.k_integral, g.k_delta}, Polynomial{g.k_integral, g.k_delta + 1.0, 2.0 * xi * t, t * t}};
}

double vy_gain(double xi_bar, double t_bar) { return 1.0 / (4.0 * kGravity * xi_bar * t_bar); }
double height_gain(double xi_bar, double t_bar) { return 1.0 / (8.0 * xi_bar * t_bar); }

TransferFunction vy_loop_simple(double xi_bar, double t_bar, double k_vy) {
  const TransferFunction simple_ny{Polynomial{1.0}, Polynomial{1.0, 2.0 * xi_bar * t_bar, t_bar * t_bar}};  // (8)
  return stability::close_through_integrator(simple_ny, kGravity * k_vy);
}

TransferFunction height_loop_simple(double xi_bar, double t_bar, double k_vy, double k_h) {
  return stability::close_through_integrator(vy_loop_simple(xi_bar, t_bar, k_vy), k_h);
}

TransferFunction step_difference(double xi, double t, double xi_opt) {
  const TransferFunction ny = ny_loop(xi, t, astatic_ny_gains(xi, t));
  const Polynomial model{1.0, 2.0 * xi_opt * t, t * t};
  // 1/(p E) − N/(p D) = (D − N E) / (p E D); D(0) = N(0), so p divides the numerator exactly.
  const Polynomial num = ny.den - ny.num * model;
  const stability::Division d = stability::divide(num, Polynomial{0.0, 1.0});
  return {d.quotient, model * ny.den};
}

double optimal_damping(double xi) {
  // Golden-section search of I(ξopt) (unimodal on the bracket: a single minimum, [L] (61)).
  const auto ise = [&](double z) { return stability::integral_square_error(step_difference(xi, 1.0, z)); };
  double a = 0.2, b = 2.0;
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = ise(c), fd = ise(d);
  while (b - a > 1e-10) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - r * (b - a), fc = ise(c);
    } else {
      a = c, c = d, fc = fd, d = a + r * (b - a), fd = ise(d);
    }
  }
  return 0.5 * (a + b);
}

double astatic_vy_gain(double xi_opt, double t, double weight) { return weight / (4.0 * kGravity * xi_opt * t); }
double astatic_height_gain(double xi_opt, double t, double weight) { return weight / (8.0 * xi_opt * t); }

TransferFunction vy_loop_astatic(double xi, double t, const NyGains& g, double k_vy) {
  return stability::close_through_integrator(ny_loop(xi, t, g), kGravity * k_vy);
}

TransferFunction height_loop_astatic(double xi, double t, const NyGains& g, double k_vy, double k_h) {
  return stability::close_through_integrator(vy_loop_astatic(xi, t, g, k_vy), k_h);
}

TransferFunction height_loop_with_integral(double xi, double t, const NyGains& g, double k_vy, double k_h, double k_hi) {
  const TransferFunction vy = vy_loop_astatic(xi, t, g, k_vy);  // H = ∫Vy, Vy_cmd = (k_H + k_HI/p)(H_cmd − H)
  return stability::unity_feedback({stability::Polynomial{k_hi, k_h} * vy.num, stability::Polynomial{0.0, 0.0, 1.0} * vy.den});
}

}  // namespace landsim::control
