#pragma once
// A rational transfer function W(p) = num(p) / den(p), the form every loop of docs/specification.md §5–§7 is designed
// in.
#include "landsim/stability/polynomial.hpp"

namespace landsim::stability {

struct TransferFunction {
  Polynomial num;
  Polynomial den;
  double dc_gain() const { return num[0] / den[0]; }
};

// The closed loop of an open loop G with unit negative feedback: G / (1 + G).
inline TransferFunction unity_feedback(const TransferFunction& g) { return {g.num, g.den + g.num}; }

// The next outer loop of a nested design ([L] Fig. 3): the outer output integrates the inner one (Vy = g ∫ny,
// H = ∫Vy) and the inner command is gain × (outer command − outer output); gain includes the integration's
// factor (g k_Vy, k_H). Returns outer output / outer command = gain N / (p D + gain N).
inline TransferFunction close_through_integrator(const TransferFunction& inner, double gain) {
  return unity_feedback({gain * inner.num, Polynomial{0.0, 1.0} * inner.den});
}

}  // namespace landsim::stability
