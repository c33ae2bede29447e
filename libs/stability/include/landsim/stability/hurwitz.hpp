#pragma once
// docs/specification.md §8, [H] §3–§6: the Hurwitz matrix and its minors, the simple necessary conditions (4.4)/(4.5),
// the multidimensional algebraic stability margins μk (5.2), and the sufficient condition Σ μk < 1 (6.2).
#include <Eigen/Core>
#include <vector>

#include "landsim/stability/polynomial.hpp"

namespace landsim::stability {

// [H] (4.1): n×n, a1 a3 a5 … in the first row, a0 a2 a4 … in the second, each next pair shifted right by one;
// element (i, j) = a_{2j+1−i}, zero outside 0…n. (It is the classical Hurwitz matrix of the reversed polynomial
// s^n P(1/s), whose roots are the reciprocals of P's: the verdict on stability is the same.)
Eigen::MatrixXd hurwitz_matrix(const Polynomial& p);
// The leading principal minors Δ1 … Δn of hurwitz_matrix(p).
std::vector<double> hurwitz_minors(const Polynomial& p);
// Every root in the open left half plane: all coefficients positive and every Hurwitz minor positive.
bool is_hurwitz(const Polynomial& p);

// [H] (4.3): Δk = a_k a_{k+1} − a_{k−1} a_{k+2}, k = 1 … n−2; (4.4) asks each to be positive.
std::vector<double> necessary_determinants(const Polynomial& p);
// [H] (4.4)/(4.5): all coefficients positive and every Δk > 0 (equivalently every μk < 1). Never false for a
// stable polynomial.
bool necessary_condition(const Polynomial& p);

// [H] (5.2): μk = a_k a_{k+3} / (a_{k+1} a_{k+2}), k = 0 … n−3 (empty below degree 3).
std::vector<double> stability_margins(const Polynomial& p);
// [H] (6.2): all coefficients positive and Σ μk < 1. Never true for an unstable polynomial.
bool sufficient_condition(const Polynomial& p);

}  // namespace landsim::stability
