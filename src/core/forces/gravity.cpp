#include "forces/gravity.h"

#include "parallel/kernel_clones.h"

namespace a3 {

namespace {
// f_q += w_q for q in [0, count): the particles' weights m_i g, coordinate by coordinate.
A3_KERNEL_BODY void addWeightsBody(double* __restrict f, const double* __restrict w, long count) {
  for (long q = 0; q < count; ++q) f[q] += w[q];
}
A3_KERNEL_CLONES(addWeights, addWeightsBody)
}  // namespace

Gravity::Gravity(Eigen::VectorXd masses, const Eigen::Vector3d& g)
    : masses_(std::move(masses)), g_(g), weights_(3, masses_.size()) {
  // W_i = m_i g, once: each evaluation adds the same products.
  for (Eigen::Index i = 0; i < masses_.size(); ++i)
    for (int c = 0; c < 3; ++c) weights_(c, i) = masses_[i] * g_[c];
}

void Gravity::addForces(ConstPoints x, ConstPoints v, double t, Points f) const {
  addRangeForces(x, v, t, f, 0, static_cast<int>(f.cols()));
}

void Gravity::addRangeForces(ConstPoints, ConstPoints, double, Points f, int begin, int end) const {
  // F_i = m_i g, in one pass over the particles.
  addWeights(f.data() + 3 * long(begin), weights_.data() + 3 * long(begin), 3 * long(end - begin));
}

double Gravity::potentialEnergy(ConstPoints x, double) const {
  // U = -Σ m_i g·x_i
  return -(g_.transpose() * x).dot(masses_);
}

}  // namespace a3
