#include "a3/springs.h"

#include <algorithm>
#include <cmath>

#include "a3/force_jacobian.h"

namespace a3 {

namespace {
// Below this length (relative to nothing: scenes are unit-sized) a spring has no direction.
constexpr double kTinyLength = 1e-12;
}  // namespace

int Springs::add(int i, int j, double restLength, double stiffness, SpringKind kind) {
  i_.push_back(i);
  j_.push_back(j);
  rest_.push_back(restLength);
  k_.push_back(stiffness);
  kind_.push_back(kind);
  return size() - 1;
}

int Springs::count(SpringKind kind) const {
  return static_cast<int>(std::count(kind_.begin(), kind_.end(), kind));
}

void Springs::addForces(ConstPoints x, ConstPoints, double, Points f) const {
  const int m = size();
  const double* px = x.data();
  double* pf = f.data();
  for (int s = 0; s < m; ++s) {
    const int a = 3 * i_[s];
    const int b = 3 * j_[s];
    const double dx = px[a] - px[b];
    const double dy = px[a + 1] - px[b + 1];
    const double dz = px[a + 2] - px[b + 2];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double restOverLen = len > kTinyLength ? rest_[s] / len : 0.0;
    // F_i = -k (|d| - r) d/|d| = -k (1 - r/|d|) d
    const double c = -k_[s] * (1.0 - restOverLen);
    pf[a] += c * dx;
    pf[a + 1] += c * dy;
    pf[a + 2] += c * dz;
    pf[b] -= c * dx;
    pf[b + 1] -= c * dy;
    pf[b + 2] -= c * dz;
  }
}

double Springs::potentialEnergy(ConstPoints x, double) const {
  double u = 0.0;
  for (int s = 0; s < size(); ++s) {
    const double stretch = (x.col(i_[s]) - x.col(j_[s])).norm() - rest_[s];
    u += 0.5 * k_[s] * stretch * stretch;
  }
  return u;
}


// ∂F_i/∂x_i for F_i = -k (1 - r/l) d, l = |d|, u = d/l:
//   K = -k [u uᵀ + (1 - r/l) (I - u uᵀ)].
// Along the spring the stiffness is k > 0; across it, (1 - r/l) is negative when the spring is
// compressed (l < r), which makes K indefinite and the implicit system matrix M - h² ∂F/∂x
// possibly indefinite, so conjugate gradients could fail. We clamp the transverse factor to
// max(0, 1 - r/l) (rather than dropping the transverse term altogether): stretched springs keep
// their exact Jacobian, compressed ones lose only the part that would make -K indefinite, and
// -K stays positive semidefinite. A spring shorter than kTinyLength has no direction; there the
// force is -k d, whose Jacobian -k I we use.
void Springs::addJacobians(ConstPoints x, ConstPoints, double, ForceJacobian& J) const {
  const int m = size();
  if (J.recording()) {
    for (int s = 0; s < m; ++s) J.addPairDx(first(s), second(s), Eigen::Matrix3d::Zero());
    return;
  }
  for (int s = 0; s < m; ++s) {
    const int a = first(s), b = second(s);
    const Eigen::Vector3d d = x.col(a) - x.col(b);
    const double len = d.norm();
    Eigen::Matrix3d K;
    if (len > kTinyLength) {
      const Eigen::Vector3d u = d / len;
      const double transverse = std::max(0.0, 1.0 - restLength(s) / len);
      const Eigen::Matrix3d uu = u * u.transpose();
      K = -stiffness(s) * (uu + transverse * (Eigen::Matrix3d::Identity() - uu));
    } else {
      K = -stiffness(s) * Eigen::Matrix3d::Identity();
    }
    J.addPairDx(a, b, K);
  }
}

}  // namespace a3
