#pragma once
// Preconditioned conjugate gradients, matrix-free: a3's one CG loop (implicit Euler's velocity
// solve, the rigid constraints' multipliers, the exact strain limit's corrections).

namespace a3 {

/// r·r and r·z, z = P⁻¹ r, of a residual r.
struct Residual {
  double rr = 0.0;
  double rz = 0.0;
};

struct ConjugateGradientsResult {
  int iterations = 0;
  double rr = 0.0;  ///< r·r of the last residual
};

/// Solves A y = b, A symmetric positive definite and P a symmetric positive definite
/// preconditioner, from the state the caller has set up: y, r = b - A y, z = P⁻¹ r, p = z, and
/// `start`, their r·r and r·z. Each iteration is
///   α = (r·z) / (p·A p),  y += α p,  r -= α A p,  z = P⁻¹ r,  β = (r·z)_new / (r·z),  p = z + β p,
/// through three callables over the caller's vectors (so that a caller can fuse its passes and
/// split them over threads): product() sets q = A p and returns p·q; step(α) updates y, r and z
/// and returns the new Residual; direction(β) sets p = z + β p. Before each iteration
/// done(iterations so far, r·r) may stop it; it stops by itself where p·A p is not positive (no
/// curvature along p: round-off on a singular system, or NaN).
template <class Product, class Step, class Direction, class Done>
ConjugateGradientsResult conjugateGradients(Residual start, Product&& product, Step&& step,
                                            Direction&& direction, Done&& done) {
  ConjugateGradientsResult result;
  result.rr = start.rr;
  double rz = start.rz;
  while (!done(result.iterations, result.rr)) {
    const double pq = product();
    if (!(pq > 0.0)) break;
    const Residual next = step(rz / pq);
    result.rr = next.rr;
    direction(next.rz / rz);
    rz = next.rz;
    ++result.iterations;
  }
  return result;
}

}  // namespace a3
