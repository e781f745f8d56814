#include "linalg/row_solver.h"

namespace a3 {

double RowSolver::scale(const double* b) const {
  double bb = 0.0;
  for (int k = 0; k < m_; ++k) {
    const ConstraintRow& r = rows_[k];
    const double d = w_[r.i] * r.gi.squaredNorm() + w_[r.j] * r.gj.squaredNorm();
    s_.diag[k] = d;
    s_.inverse[k] = d > 0.0 ? 1.0 / ((1.0 + epsilon_) * d) : 0.0;
    if (d > 0.0) bb += b[k] * b[k];
  }
  return bb;
}

void RowSolver::multiply(const double* p, double* q) const {
  auto s = [&](int i) { return Eigen::Map<Eigen::Vector3d>(s_.spread + 3 * i); };
  for (int k = 0; k < m_; ++k) {
    s(rows_[k].i).setZero();
    s(rows_[k].j).setZero();
  }
  // s_i = Σ_{rows k touching i} g_ki p_k
  for (int k = 0; k < m_; ++k) {
    const ConstraintRow& r = rows_[k];
    s(r.i) += r.gi * p[k];
    s(r.j) += r.gj * p[k];
  }
  for (int k = 0; k < m_; ++k) {
    const ConstraintRow& r = rows_[k];
    q[k] = w_[r.i] * r.gi.dot(s(r.i)) + w_[r.j] * r.gj.dot(s(r.j)) + epsilon_ * s_.diag[k] * p[k];
  }
}

double RowSolver::startResidual(const double* b, double* y, bool warm, double bb) const {
  auto fromZero = [&] {
    for (int k = 0; k < m_; ++k) {
      y[k] = 0.0;
      s_.r[k] = s_.diag[k] > 0.0 ? b[k] : 0.0;
    }
    return bb;
  };
  if (!warm) return fromZero();
  for (int k = 0; k < m_; ++k)
    if (!(s_.diag[k] > 0.0) || !std::isfinite(y[k])) y[k] = 0.0;
  multiply(y, s_.q);
  double rr = 0.0;
  for (int k = 0; k < m_; ++k) {
    s_.r[k] = s_.diag[k] > 0.0 ? b[k] - s_.q[k] : 0.0;
    rr += s_.r[k] * s_.r[k];
  }
  return rr <= bb ? rr : fromZero();
}

void RowSolver::addWeightedTranspose(const double* y, Points out) const {
  // out_i += w_i Σ_k g_ki y_k
  for (int k = 0; k < m_; ++k) {
    const ConstraintRow& r = rows_[k];
    out.col(r.i) += w_[r.i] * y[k] * r.gi;
    out.col(r.j) += w_[r.j] * y[k] * r.gj;
  }
}

double RowSolver::unmet(const double* y) const {
  double e2 = 0.0;
  for (int k = 0; k < m_; ++k) {
    const double e = s_.r[k] + epsilon_ * s_.diag[k] * y[k];
    e2 += e * e;
  }
  return std::sqrt(e2);
}

}  // namespace a3
