#pragma once
// Real polynomials P(s) = a0 + a1 s + … + an s^n, coefficients in ascending powers as the seeds write them
// ([H] (3.1), [L] (59)). The arithmetic the loop designs of docs/specification.md §5–§6 need: sums, products, division
// with remainder (the "division without remainder" of [L] (6)–(7) and [R] (15)–(16)), evaluation and roots.
#include <complex>
#include <initializer_list>
#include <vector>

namespace landsim::stability {

class Polynomial {
 public:
  Polynomial() = default;
  Polynomial(std::initializer_list<double> ascending);
  explicit Polynomial(std::vector<double> ascending);

  // Degree of the highest non-zero coefficient; −1 for the zero polynomial.
  int degree() const { return static_cast<int>(a_.size()) - 1; }
  // Coefficient of s^k (0 outside 0…degree).
  double operator[](int k) const { return k < 0 || k > degree() ? 0.0 : a_[static_cast<std::size_t>(k)]; }
  const std::vector<double>& coefficients() const { return a_; }
  double operator()(double s) const;
  std::complex<double> operator()(std::complex<double> s) const;
  std::vector<std::complex<double>> roots() const;  // companion-matrix eigenvalues (Eigen)

  friend Polynomial operator+(const Polynomial& p, const Polynomial& q);
  friend Polynomial operator-(const Polynomial& p, const Polynomial& q);
  friend Polynomial operator*(const Polynomial& p, const Polynomial& q);
  friend Polynomial operator*(double c, const Polynomial& p);

 private:
  void trim();
  std::vector<double> a_;
};

struct Division {
  Polynomial quotient;
  Polynomial remainder;
};
// n = quotient · d + remainder, deg remainder < deg d. Throws std::invalid_argument for d = 0.
Division divide(const Polynomial& n, const Polynomial& d);

// P(−s): the mirror image used by the integral square error.
Polynomial mirrored(const Polynomial& p);

}  // namespace landsim::stability
