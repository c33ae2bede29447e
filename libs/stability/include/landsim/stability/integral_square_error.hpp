#pragma once
// docs/specification.md §8, [L] (60): the integral square error I = ∫0^∞ h(t)² dt of the impulse response h of a
// strictly proper W(p) = B(p)/A(p) (A Hurwitz, deg B < deg A = n), by the determinant formula I = det B / (2 a_n det
// A).
//
// A is n×n with A(j, k) = (−1)^{j+k} a_{2k−j} (zero outside 0…n), and B is A with its last row replaced by
// B_k = (−1)^k × [coefficient of p^{2k} in B(p)B(−p)], i.e. B0 = b0², B1 = b1² − 2 b0 b2, B2 = b2² − 2 b1 b3 + 2 b0 b4,
// … It is Cramer's rule on A(p)X(−p) + A(−p)X(p) = B(p)B(−p) with I = x_{n−1}/a_n (the residues of the left half
// plane). For n = 5 this is the matrix printed in [L] (60), except its last element, printed a1, which is a4
// (the pattern of the rows and the test against numerical integration say so).
#include <Eigen/Core>

#include "landsim/stability/transfer_function.hpp"

namespace landsim::stability {

Eigen::MatrixXd ise_matrix(const Polynomial& den);
// Throws std::invalid_argument if W is not strictly proper or its denominator is not Hurwitz.
double integral_square_error(const TransferFunction& w);

}  // namespace landsim::stability
