#pragma once
// Internal: the fused explicit update of one cell, shared by the scalar kernels (CSR, ELL,
// the IMEX reaction pass). The arithmetic is react()'s (system.hpp) operation for operation,
// with the model fixed at compile time; the SIMD grid kernel repeats it in vector form.

#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd::detail {

/// What one explicit step needs besides the cells' own values.
struct CellConstants {
  double rate = 0.0, feed = 0.0, feed_kill = 0.0, kappa = 0.0, sigma = 0.0, rate_nu = 0.0;
  double da = 0.0, db = 0.0;            ///< diffusivities
  double floor_a = 0.0, floor_b = 0.0;  ///< lower bounds (see concentration_floor)
  static CellConstants of(const Reaction& r);
};

/// react() for model M: the same operations in the same order (so the same bits).
template <ReactionModel M>
inline void reaction_terms(const CellConstants& k, double beta, double a, double b, double& f,
                           double& g) {
  if constexpr (M == ReactionModel::turk) {
    const double ab = a * b;
    f = k.rate * (16.0 - ab);
    g = k.rate * ((ab - b) - beta);
  } else if constexpr (M == ReactionModel::gray_scott) {
    const double ab2 = (a * b) * b;
    f = -ab2 + k.feed * (1.0 - a);
    g = ab2 - k.feed_kill * b;
  } else {
    const double a2 = a * a;
    f = k.rate * ((a2 / ((1.0 + k.kappa * a2) * b) - a) + k.sigma);
    g = k.rate_nu * (a2 - b);
  }
}

/// max(x, floor) with std::max's NaN behaviour: a NaN x stays NaN (never hidden by the floor).
inline double at_least(double x, double floor) {
  return x < floor ? floor : x;
}

/// One cell's step from its values (a, b), its Laplacian sums (la, lb) = (L a)_i, (L b)_i and
/// 1 / M_i: u + dt·(reaction + D·M⁻¹(L u)), floored.
template <ReactionModel M>
inline void update_cell(const CellConstants& k, double beta, double a, double b, double la,
                        double lb, double inverse_mass, double dt, double& next_a, double& next_b) {
  la *= inverse_mass;
  lb *= inverse_mass;
  double f, g;
  reaction_terms<M>(k, beta, a, b, f, g);
  next_a = at_least(a + dt * (f + k.da * la), k.floor_a);
  next_b = at_least(b + dt * (g + k.db * lb), k.floor_b);
}

/// Calls body.template operator()<M>() for the reaction's model: one switch per kernel call,
/// not per cell.
template <class Body>
inline void with_model(ReactionModel model, Body&& body) {
  switch (model) {
    case ReactionModel::turk:
      return body.template operator()<ReactionModel::turk>();
    case ReactionModel::meinhardt:
      return body.template operator()<ReactionModel::meinhardt>();
    case ReactionModel::gray_scott:
      return body.template operator()<ReactionModel::gray_scott>();
  }
}

}  // namespace texgen::surfaces::rd::detail
