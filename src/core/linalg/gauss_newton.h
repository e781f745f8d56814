#pragma once
// Gauss-Newton projection onto constraint rows C(x) = 0 in the mass metric: a3's one (the rigid
// projection, the strain limit's exact stage). Each correction is the smallest in the norm of
// M = W⁻¹ that satisfies the rows linearized at x,
//   x ← x + W Jᵀ δ,   (J W Jᵀ + ε D) δ = -C(x),
// so that pinned particles (w = 0) never move and momentum is kept; δ by the rows' CG
// (linalg/row_solver.h).

#include "linalg/row_solver.h"

namespace a3 {

struct GaussNewtonResult {
  int corrections = 0;       ///< Gauss-Newton corrections made
  int linearIterations = 0;  ///< CG iterations over all of them
};

/// For it = 0, 1, …: linearize(x) evaluates the rows at x (C and J) and returns the RowSolver
/// over them (their number may change from one correction to the next); done(it) may end it
/// there; otherwise x ← x + W Jᵀ δ, δ by CG from 0 on the right-hand side -C until
/// stop(iterations, r·r, |C|²). rhs and delta are the caller's, one value per row.
template <class Linearize, class Done, class Stop>
GaussNewtonResult gaussNewtonProject(Points x, double* rhs, double* delta, Linearize&& linearize,
                                     Done&& done, Stop&& stop) {
  GaussNewtonResult result;
  for (int it = 0;; ++it) {
    const RowSolver rows = linearize(x);
    if (done(it)) return result;
    const ConstraintRow* const row = rows.rows();
    for (int k = 0; k < rows.size(); ++k) rhs[k] = -row[k].c;
    const double cc = rows.scale(rhs);
    result.linearIterations +=
        rows.solve(rhs, delta, false, cc,
                   [&](int iterations, double rr) { return stop(iterations, rr, cc); })
            .iterations;
    rows.addWeightedTranspose(delta, x);
    ++result.corrections;
  }
}

}  // namespace a3
