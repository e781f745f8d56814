#include "forces/triangle_stretch_shear.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "a3/force_jacobian.h"
#include "system/divergence.h"

namespace a3 {

namespace {
// Below this length w_u (or w_v) has no direction: the triangle is crushed flat along u.
constexpr double kTinyLength = 1e-12;

void requireNonNegative(const char* field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("triangle stretch and shear: ") + field + ": found " +
                                std::to_string(value) + ", expected a finite number >= 0");
}

}  // namespace

// w_u and w_v of a triangle at x, their lengths and unit vectors (0 when crushed).
struct TriangleStretchShear::Frame {
  Eigen::Vector3d wu, wv, nu, nv;
  double lu, lv;
};

TriangleStretchShear::Frame TriangleStretchShear::frameOf(const Triangle& T, ConstPoints x) {
  Frame F;
  // w_u = Σ_k du_k x_k, w_v = Σ_k dv_k x_k (the du_k, dv_k sum to 0: translations drop out)
  F.wu = T.du[0] * x.col(T.p[0]) + T.du[1] * x.col(T.p[1]) + T.du[2] * x.col(T.p[2]);
  F.wv = T.dv[0] * x.col(T.p[0]) + T.dv[1] * x.col(T.p[1]) + T.dv[2] * x.col(T.p[2]);
  F.lu = F.wu.norm();
  F.lv = F.wv.norm();
  F.nu = F.lu > kTinyLength ? Eigen::Vector3d(F.wu / F.lu) : Eigen::Vector3d::Zero();
  F.nv = F.lv > kTinyLength ? Eigen::Vector3d(F.wv / F.lv) : Eigen::Vector3d::Zero();
  return F;
}

TriangleStretchShear::TriangleStretchShear(const std::vector<Eigen::Vector3i>& triangles,
                                           const Eigen::Matrix2Xd& uv, double stretch, double shear,
                                           double damping, TriangleJacobian jacobian)
    : kStretch_(stretch), kShear_(shear), damping_(damping), jacobian_(jacobian) {
  requireNonNegative("stretch", stretch);
  requireNonNegative("shear", shear);
  requireNonNegative("damping", damping);
  tri_.reserve(triangles.size());
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const Eigen::Vector3i& t = triangles[k];
    for (int c = 0; c < 3; ++c)
      if (t[c] < 0 || t[c] >= uv.cols())
        throw std::invalid_argument("triangle stretch and shear: triangle " + std::to_string(k) +
                                    " names particle " + std::to_string(t[c]) + ", expected 0.." +
                                    std::to_string(uv.cols() - 1));
    // [w_u w_v] = [Δx_1 Δx_2] D⁻¹ with D = [[Δu_1, Δu_2], [Δv_1, Δv_2]] (rest coordinates), so
    // w_u = (Δv_2 Δx_1 - Δv_1 Δx_2) / det D and w_v = (Δu_1 Δx_2 - Δu_2 Δx_1) / det D.
    const Eigen::Vector2d d1 = uv.col(t[1]) - uv.col(t[0]), d2 = uv.col(t[2]) - uv.col(t[0]);
    const double det = d1.x() * d2.y() - d2.x() * d1.y();
    const double scale = d1.squaredNorm() + d2.squaredNorm();
    if (!(std::abs(det) > 1e-12 * scale))
      throw std::invalid_argument("triangle stretch and shear: triangle " + std::to_string(k) +
                                  " has no area in its rest (u, v) coordinates");
    Triangle T;
    for (int c = 0; c < 3; ++c) T.p[c] = t[c];
    T.du[1] = d2.y() / det;
    T.du[2] = -d1.y() / det;
    T.du[0] = -(T.du[1] + T.du[2]);
    T.dv[1] = -d2.x() / det;
    T.dv[2] = d1.x() / det;
    T.dv[0] = -(T.dv[1] + T.dv[2]);
    T.area = 0.5 * std::abs(det);
    tri_.push_back(T);
  }
}

Eigen::Vector3d TriangleStretchShear::strains(ConstPoints x, int k) const {
  const Frame F = frameOf(tri_[k], x);
  return {F.lu - 1.0, F.lv - 1.0, F.wu.dot(F.wv)};
}

void TriangleStretchShear::addForces(ConstPoints x, ConstPoints v, double, Points f) const {
  for (const Triangle& T : tri_) addTriangleForce(T, frameOf(T, x), v, f);
}

double TriangleStretchShear::potentialEnergy(ConstPoints x, double) const {
  // ½ (k / a) C² = ½ k a ε² per condition
  double u = 0.0;
  for (const Triangle& T : tri_) {
    const Frame F = frameOf(T, x);
    const double shear = F.wu.dot(F.wv);
    u += 0.5 * T.area *
         (kStretch_ * ((F.lu - 1.0) * (F.lu - 1.0) + (F.lv - 1.0) * (F.lv - 1.0)) +
          kShear_ * shear * shear);
  }
  return u;
}

void TriangleStretchShear::addJacobians(ConstPoints x, ConstPoints, double,
                                        ForceJacobian& J) const {
  if (J.recording()) {
    recordPattern(J);
    return;
  }
  for (const Triangle& T : tri_) addTriangleJacobian(T, frameOf(T, x), J);
}

// One frame per triangle for both.
void TriangleStretchShear::addForcesAndJacobians(ConstPoints x, ConstPoints v, double t, Points f,
                                                 ForceJacobian& J) const {
  if (J.recording()) {
    addForces(x, v, t, f);
    recordPattern(J);
    return;
  }
  for (const Triangle& T : tri_) {
    const Frame F = frameOf(T, x);
    addTriangleForce(T, F, v, f);
    addTriangleJacobian(T, F, J);
  }
}

void TriangleStretchShear::recordPattern(ForceJacobian& J) const {
  const Eigen::Matrix3d zero = Eigen::Matrix3d::Zero();
  for (const Triangle& T : tri_)
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j)
        J.addSymmetric(T.p[i], T.p[j], zero, damping_ != 0 ? &zero : nullptr);
}

// With ∂C_u/∂x_k = a du_k n_u, ∂C_v/∂x_k = a dv_k n_v and ∂C_s/∂x_k = a (du_k w_v + dv_k w_u),
// and a condition's scalar s = (k / a) C + k_d Ċ, the forces -Σ_C s ∂C/∂x_k collect into
//   F_k = -a (du_k G_u + dv_k G_v),  G_u = s_u n_u + s_s w_v,  G_v = s_v n_v + s_s w_u,
// where Ċ_u = a n_u·ẇ_u, Ċ_s = a (ẇ_u·w_v + w_u·ẇ_v) and ẇ_u = Σ_k du_k v_k.
void TriangleStretchShear::addTriangleForce(const Triangle& T, const Frame& F, ConstPoints v,
                                            Points f) const {
  const double a = T.area;
  const double ks = kStretch_ / a, kh = kShear_ / a;
  double su = ks * a * (F.lu - 1.0);
  double sv = ks * a * (F.lv - 1.0);
  double ss = kh * a * F.wu.dot(F.wv);
  if (damping_ != 0) {
    const Eigen::Vector3d wuDot =
        T.du[0] * v.col(T.p[0]) + T.du[1] * v.col(T.p[1]) + T.du[2] * v.col(T.p[2]);
    const Eigen::Vector3d wvDot =
        T.dv[0] * v.col(T.p[0]) + T.dv[1] * v.col(T.p[1]) + T.dv[2] * v.col(T.p[2]);
    su += damping_ * ks * a * F.nu.dot(wuDot);
    sv += damping_ * ks * a * F.nv.dot(wvDot);
    ss += damping_ * kh * a * (wuDot.dot(F.wv) + F.wu.dot(wvDot));
  }
  const Eigen::Vector3d Gu = su * F.nu + ss * F.wv;
  const Eigen::Vector3d Gv = sv * F.nv + ss * F.wu;
  for (int c = 0; c < 3; ++c) f.col(T.p[c]) -= a * (T.du[c] * Gu + T.dv[c] * Gv);
}

// ∂F_i/∂x_j = -Σ_C (k / a) (∂C/∂x_i ∂C/∂x_jᵀ + C ∂²C/∂x_i∂x_j), per condition:
//   stretch along u: -k a du_i du_j [n_u n_uᵀ + (1 - 1/|w_u|) (I - n_u n_uᵀ)] (as a spring:
//     along w_u the stiffness, across it the tension 1 - 1/|w_u|, negative when compressed);
//   shear: -(k_s / a) g_i g_jᵀ - k_s C_s (du_i dv_j + dv_i du_j) I, g_i = a (du_i w_v + dv_i w_u).
// kDefinite clamps the transverse stretch factor to max(0, 1 - 1/|w|) and drops the shear's
// second term (du dvᵀ + dv duᵀ has eigenvalues of both signs), which leaves the Gauss-Newton
// part Σ (k / a) ∂C ∂Cᵀ, positive semidefinite once negated, plus the stretched triangles' own
// transverse stiffness: the implicit system matrix stays positive definite.
// The dampers give ∂F_i/∂v_j = -k_d ∂C/∂x_i ∂C/∂x_jᵀ (exact). Their ∂F/∂x (terms in Ċ and in
// ∂Ċ/∂x, zero at rest) is left out, as Baraff and Witkin do: it is not symmetric.
void TriangleStretchShear::addTriangleJacobian(const Triangle& T, const Frame& F,
                                               ForceJacobian& J) const {
  const bool damped = damping_ != 0;
  const bool exact = jacobian_ == TriangleJacobian::kExact;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const double a = T.area;
  auto stretchBlock = [&](double length, const Eigen::Vector3d& n) -> Eigen::Matrix3d {
    if (!(length > kTinyLength)) return kStretch_ * a * I;
    const double transverse = exact ? 1.0 - 1.0 / length : std::max(0.0, 1.0 - 1.0 / length);
    const Eigen::Matrix3d nn = n * n.transpose();
    return kStretch_ * a * (nn + transverse * (I - nn));
  };
  // -∂F/∂x = du_i du_j Mu + dv_i dv_j Mv + (k_s / a) g_i g_jᵀ
  //          (+ k_s C_s (du_i dv_j + dv_i du_j) I when exact)
  const Eigen::Matrix3d Mu = stretchBlock(F.lu, F.nu), Mv = stretchBlock(F.lv, F.nv);
  const Eigen::Matrix3d Du = kStretch_ * a * F.nu * F.nu.transpose();
  const Eigen::Matrix3d Dv = kStretch_ * a * F.nv * F.nv.transpose();
  const double kh = kShear_ / a;
  const double shearC = kShear_ * a * F.wu.dot(F.wv);  // k_s C_s
  Eigen::Vector3d g[3];
  for (int c = 0; c < 3; ++c) g[c] = a * (T.du[c] * F.wv + T.dv[c] * F.wu);
  // Blocks (i, j), j >= i; (j, i) is the transpose.
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      const Eigen::Matrix3d gg = kh * g[i] * g[j].transpose();
      Eigen::Matrix3d K = T.du[i] * T.du[j] * Mu + T.dv[i] * T.dv[j] * Mv + gg;
      if (exact) K += shearC * (T.du[i] * T.dv[j] + T.dv[i] * T.du[j]) * I;
      const Eigen::Matrix3d D = -damping_ * (T.du[i] * T.du[j] * Du + T.dv[i] * T.dv[j] * Dv + gg);
      J.addSymmetric(T.p[i], T.p[j], -K, damped ? &D : nullptr);
    }
}

std::optional<std::string> TriangleStretchShear::findDivergence(ConstPoints x) const {
  for (int k = 0; k < size(); ++k) {
    const Frame F = frameOf(tri_[k], x);
    if (F.lu > kTornStretch || F.lv > kTornStretch) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "triangle %d (particles %d, %d, %d) torn beyond %g times its rest size "
                    "(%.3g along u, %.3g along v)",
                    k, tri_[k].p[0], tri_[k].p[1], tri_[k].p[2], kTornStretch, F.lu, F.lv);
      return std::string(buf);
    }
  }
  return std::nullopt;
}

}  // namespace a3
