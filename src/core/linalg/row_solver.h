#pragma once
// The linear algebra of m scalar constraint rows on pairs of particles (ConstraintRow of
// a3/bilateral_constraint.h: C_k, g_ki = ∂C_k/∂x_i, g_kj = ∂C_k/∂x_j), W the inverse masses (0
// for pinned particles):
//   (J W Jᵀ + ε D) y = b,   D_kk = w_i |g_ki|² + w_j |g_kj|²,
// by conjugate gradients preconditioned by P = (1 + ε) D, and out += W Jᵀ y. J W Jᵀ is never
// formed: (J W Jᵀ p)_k = w_i g_ki·s_i + w_j g_kj·s_j with s = Jᵀ p. The compliance ε D keeps the
// matrix definite whenever D is, so a redundant set (a duplicated rod, a rigid quad of springs)
// has a unique y. A row whose particles are all pinned (D_kk = 0) is a zero row and column: it
// is left out (y_k = 0, its b_k ignored).
//
// The rigid constraints' force and projection and the strain limit's exact stage solve with
// it. It only views its rows and scratch: each user owns them (members behind a lock, or the
// thread's scratch), so nothing here allocates.

#include <cmath>

#include "a3/bilateral_constraint.h"
#include "linalg/conjugate_gradients.h"

namespace a3 {

/// The solver's vectors, the user's: m values each, and `spread` 3 for every particle a row
/// touches (column i of a 3 × n block).
struct RowScratch {
  double *diag, *inverse, *r, *z, *p, *q;
  double* spread;
};

class RowSolver {
 public:
  RowSolver(const ConstraintRow* rows, int m, const double* w, double epsilon, RowScratch s)
      : rows_(rows), m_(m), w_(w), epsilon_(epsilon), s_(s) {}

  int size() const { return m_; }
  const ConstraintRow* rows() const { return rows_; }
  /// D and P⁻¹ of the rows; returns |b|² over the rows kept. Call it before solve.
  double scale(const double* b) const;
  /// q = (J W Jᵀ + ε D) p over the rows; p and q must not be the scratch's.
  void multiply(const double* p, double* q) const;
  /// CG on (J W Jᵀ + ε D) y = b (bb = |b|² from scale), from y = 0 or, with `warm`, from y as
  /// given unless that guess is worse than 0; before each iteration stop(iterations, r·r)
  /// may end it. The residual r stays in the scratch.
  template <class Stop>
  ConjugateGradientsResult solve(const double* b, double* y, bool warm, double bb,
                                 Stop&& stop) const;
  /// out += W Jᵀ y.
  void addWeightedTranspose(const double* y, Points out) const;
  /// |b - J W Jᵀ y| = |r + ε D y| after solve: what the solution leaves unmet.
  double unmet(const double* y) const;

 private:
  // r = b - A y from y (warm) or from y = 0 if that is no better; returns r·r.
  double startResidual(const double* b, double* y, bool warm, double bb) const;

  const ConstraintRow* rows_;
  int m_;
  const double* w_;
  double epsilon_;
  RowScratch s_;
};

template <class Stop>
ConjugateGradientsResult RowSolver::solve(const double* b, double* y, bool warm, double bb,
                                          Stop&& stop) const {
  const double rr = startResidual(b, y, warm, bb);
  double *const r = s_.r, *const z = s_.z, *const p = s_.p, *const q = s_.q;
  const double* const inverse = s_.inverse;
  const int m = m_;
  Residual start{rr, 0.0};
  for (int k = 0; k < m; ++k) {  // z = P⁻¹ r, p = z
    z[k] = inverse[k] * r[k];
    p[k] = z[k];
    start.rz += r[k] * z[k];
  }
  return conjugateGradients(
      start,
      [&] {  // q = A p, p·q
        multiply(p, q);
        double pq = 0.0;
        for (int k = 0; k < m; ++k) pq += p[k] * q[k];
        return pq;
      },
      [&](double alpha) {  // y += α p, r -= α q, z = P⁻¹ r
        Residual next;
        for (int k = 0; k < m; ++k) {
          y[k] += alpha * p[k];
          r[k] -= alpha * q[k];
          next.rr += r[k] * r[k];
        }
        for (int k = 0; k < m; ++k) {
          z[k] = inverse[k] * r[k];
          next.rz += r[k] * z[k];
        }
        return next;
      },
      [&](double beta) {  // p = z + β p
        for (int k = 0; k < m; ++k) p[k] = z[k] + beta * p[k];
      },
      stop);
}

}  // namespace a3
