#pragma once
// An algebraic multigrid preconditioner for implicit Euler's symmetric block matrices, whose
// work per conjugate-gradient iteration is a few products with the matrix and whose
// iteration count does not grow with the cloth's grid.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "a3/force_jacobian.h"
#include "a3/state.h"
#include "linalg/symmetric_block_matrix.h"

namespace a3 {

/// B ≈ A⁻¹ for a symmetric positive definite SymmetricBlockMatrix A of particles, one cycle of
/// aggregation multigrid with rigid-body modes (Vaněk, Mandel and Brezina 1996), a V-cycle:
///  - **Aggregates.** Each node of a coarser level stands for an aggregate of at most eight
///    particles of the finest level (three passes of pairwise matching), or of four nodes of
///    another level (two passes), matched along the strongest couplings, s_ij = ||A_ij||_F /
///    sqrt(tr A_ii tr A_jj), each node in turn with its strongest unmatched neighbour if that
///    coupling is at least a quarter of its strongest.
///  - **Rigid modes.** A coarse node has six unknowns, a translation T and a small rotation θ
///    about its aggregate's centre c, stored as two 3-vector "particles" (2I and 2I + 1) of
///    the coarse SymmetricBlockMatrix. The prolongation moves a member at x by
///    δx = T + θ × (x - c) (a translation member; a rotation member, below the second level,
///    takes θ). A cloth's soft motions bend it without stretching, which is locally a
///    rotation: with translations alone the coarse levels cannot represent them and the
///    iterations grow with the grid like block Jacobi's.
///  - **Coarse matrices** are A_c = Pᵀ A P, summed block by block from A's blocks each
///    refresh, with the members' positions of that moment; a direction P leaves out (the
///    rotation about the line of collinear members) gets a tiny diagonal.
///  - **Smoothing.** Scaled ℓ1 block Jacobi (Baker, Falgout, Kolev and Yang 2011), unknown by
///    unknown: e += M⁻¹ (r - A e) with M_i = A_ii + diag(c_i),
///    c_ia = Σ_{j≠i} Σ_b |A_ij(a, b)| sqrt(A_ii(a, a) / A_jj(b, b)). M - A is positive
///    semidefinite, so the sweep converges for every such A, with no damping to tune, whatever
///    the scales of the unknowns; and a spring, which couples only the components along it,
///    does not damp the sweep of the others (with the blocks' norms instead, the iterations
///    grew like block Jacobi's).
///  - **Cycle.** Smooth from e = 0, correct from the level below, smooth again; a last level of
///    at most kDense particles is solved exactly (dense LDLT), one that stopped shrinking is
///    smoothed twice. The pre- and post-smoothing are the same symmetric sweep, so B is
///    symmetric positive definite and plain preconditioned CG applies.
/// The aggregates are chosen once, by build(), from the values A has then; refresh() refills
/// every level from A's new values (the same pattern) and positions; apply() never allocates,
/// nor does refresh(). Particles marked excluded (implicit Euler's pins, whose rows and columns
/// are the identity) join no aggregate: B is the identity on them.
class AggregationMultigrid {
 public:
  /// Last levels with at most this many particles are solved exactly.
  static constexpr int kDense = 48;
  /// Passes of pairwise matching from the finest level, and from the others.
  static constexpr int kFinestPasses = 3;
  static constexpr int kPasses = 2;

  /// The hierarchy for A's pattern, aggregated along A's current couplings; then refresh.
  /// x: the particles' positions (3 × n).
  void build(const SymmetricBlockMatrix& A, ConstPoints x, const std::vector<char>& excluded);
  /// Every level from A's current values and the positions x (A's pattern and the particles
  /// as at build).
  void refresh(const SymmetricBlockMatrix& A, ConstPoints x);
  /// s = B r for the A last refreshed, component-major vectors of 3n (n = A.blockRows());
  /// r and s must not overlap.
  void apply(const SymmetricBlockMatrix& A, const double* r, double* s);

  /// Levels, the finest included (0 before build).
  int levels() const { return static_cast<int>(levels_.size()); }
  /// Particles of a level (level 0: A's; below, two per node).
  int particles(int level) const { return levels_[level].n; }
  /// Per node of `level` (below the last), its aggregate on level + 1 (-1: none). The nodes of
  /// level 0 are its particles; below, node I is the particles 2I (translation) and 2I + 1
  /// (rotation).
  const std::vector<int>& aggregates(int level) const { return levels_[level].aggregate; }
  /// The matrix of a level below the finest.
  const SymmetricBlockMatrix& coarseMatrix(int level) const { return levels_[level].own; }
  /// The prolongation from level + 1 to level as a dense component-major matrix, for tests.
  Eigen::MatrixXd prolongation(int level) const;
  /// The smoother M of a level (its diagonal blocks M_i, the inverses of those it stores) as a
  /// dense component-major matrix, for tests.
  Eigen::MatrixXd smoother(int level) const;

 private:
  struct Level {
    int n = 0;                     // particles
    SymmetricBlockMatrix own;      // levels below the finest (the finest is the caller's)
    ForceJacobian pattern;         // own's pattern
    std::vector<double> smoother;  // M_i⁻¹: entry (a, c) at (3a + c) n + i
    std::vector<double> coupling;  // scratch of the smoother's build (3n)
    std::vector<int> aggregate;    // per node: its node one level down, or -1
    Eigen::Matrix3Xd position;     // per particle: where it is (a rotation: its centre)
    Eigen::Matrix3Xd offset;       // per particle: position - its aggregate's centre
    std::vector<int> members;      // per node of the next level: how many nodes it holds
    // Where a block's products with the prolongation land one level down: per diagonal block
    // 3 targets (TT, TR, RR), per upper block 4 (TT, TR, RT, RR); see kDropped.
    std::vector<int> diagonalTarget, upperTarget;
    Eigen::VectorXd r, e, t;  // right-hand side, solution, scratch (3n)
  };
  // Targets: >= 0 an upper slot of the next level (kTransposed added: the product lands
  // transposed); kDropped: nowhere (an excluded particle, or a product that is zero);
  // kOnDiagonal - I: the next level's diagonal block I.
  static constexpr int kDropped = -1;
  static constexpr int kOnDiagonal = -2;
  static constexpr int kTransposed = 1 << 29;

  const SymmetricBlockMatrix& matrix(int k) const { return k == 0 ? *fine_ : levels_[k].own; }
  bool isRotation(int k, int particle) const { return k > 0 && particle % 2 == 1; }
  int nodeOf(int k, int particle) const { return k > 0 ? particle / 2 : particle; }

  // The stages of build. Per node of level k, its aggregate after the passes of pairing, and
  // their number.
  std::vector<int> aggregateNodes(int k, const std::vector<char>& excluded, int& coarse) const;
  // Level k + 1 of the aggregates `composed` of level k's nodes.
  void addCoarseLevel(int k, const std::vector<int>& composed, int coarse);
  // The coarse particle of the term (0: translation, 1: rotation) of level k's particle p.
  int coarseOf(int k, int p, int term) const;
  // next's pattern: the blocks level k's products land on.
  void coarsePattern(int k, Level& next) const;
  // Level k's diagonalTarget and upperTarget on next.
  void productTargets(int k, const Level& next);
  // Every level's smoother, scratch and vectors sized.
  void sizeScratch();

  // Level k + 1's positions and level k's offsets from level k's positions.
  void placeNodes(int k);
  // Level k + 1's values from level k's.
  void restrictMatrix(int k);
  // Level k's smoother from its matrix.
  void buildSmoother(int k);
  // The dense matrix of the last level, factorized.
  void factorizeLast();
  // e ≈ A_k⁻¹ r: one cycle at level k.
  void cycle(int k, const double* r, double* e);
  // e += M_k⁻¹ (r - A_k e), or e = M_k⁻¹ r when `fromZero`.
  void smooth(int k, const double* r, double* e, bool fromZero);
  // rc = Pᵀ t (level k's t to level k + 1) and e += P ec.
  void restrictVector(int k, const double* t, double* rc) const;
  void prolongAdd(int k, const double* ec, double* e) const;

  std::vector<Level> levels_;
  const SymmetricBlockMatrix* fine_ = nullptr;  // the caller's, during refresh and apply
  bool lastExact_ = false;  // the last level is solved by dense LDLT, else smoothed
  Eigen::MatrixXd dense_;   // the last level's matrix, component-major
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

}  // namespace a3
