#include "a3/mechanical_system.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "a3/force_jacobian.h"
#include "constraints/rigid_constraints.h"
#include "forces/springs.h"
#include "parallel/kernel_clones.h"
#include "parallel/parallel_for.h"

namespace a3 {

namespace {
// a_i = w_i F_i with w_i = 1/m_i (0 for pinned particles), for i in [0, count), in place:
// one pass over the particles (a row-wise broadcast would walk the 3×n block three times).
A3_KERNEL_BODY void scaleByInverseMassBody(double* __restrict a, const double* __restrict w,
                                           int count) {
  for (int i = 0; i < count; ++i) {
    a[3 * i] *= w[i];
    a[3 * i + 1] *= w[i];
    a[3 * i + 2] *= w[i];
  }
}
A3_KERNEL_CLONES(scaleByInverseMassClone, scaleByInverseMassBody)

void scaleByInverseMass(double* a, const double* w, int begin, int end) {
  scaleByInverseMassClone(a + 3 * long(begin), w + begin, end - begin);
}
}  // namespace

std::uint64_t MechanicalSystem::Id::next() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

MechanicalSystem::MechanicalSystem(std::string name)
    : name_(std::move(name)), rigid_(std::make_unique<RigidConstraints>()), swing_(SwingParams{}) {}
MechanicalSystem::MechanicalSystem(MechanicalSystem&&) noexcept = default;
MechanicalSystem& MechanicalSystem::operator=(MechanicalSystem&&) noexcept = default;
MechanicalSystem::~MechanicalSystem() = default;

void MechanicalSystem::addRigid(std::unique_ptr<BilateralConstraint> constraint) {
  rigid_->add(std::move(constraint), particleCount());
}

int MechanicalSystem::addParticle(const Eigen::Vector3d& x, double mass, const Eigen::Vector3d& v) {
  if (!(mass > 0.0)) throw std::invalid_argument("particle mass must be positive");
  x0_.push_back(x);
  v0_.push_back(v);
  const Eigen::Index n = mass_.size();
  mass_.conservativeResize(n + 1);
  inverseMass_.conservativeResize(n + 1);
  mass_[n] = mass;
  inverseMass_[n] = 1.0 / mass;
  return static_cast<int>(n);
}

void MechanicalSystem::pin(int i) {
  if (i < 0 || i >= particleCount()) throw std::invalid_argument("pin index outside the particles");
  for (const Pin& p : pins_)
    if (p.particle == i) return;
  inverseMass_[i] = 0.0;
  v0_[i].setZero();
  pins_.push_back({i, x0_[i]});
}

bool MechanicalSystem::removeEffect(const Effect* effect) {
  for (auto it = effects_.begin(); it != effects_.end(); ++it) {
    if (it->get() != effect) continue;
    effects_.erase(it);
    ++structureVersion_;
    return true;
  }
  return false;
}

void MechanicalSystem::finalize() {
  const int n = particleCount();
  State X(6 * n);
  Points x = positions(X);
  Points v = velocities(X);
  for (int i = 0; i < n; ++i) {
    x.col(i) = x0_[i];
    v.col(i) = v0_[i];
  }
  setInitialState(X, 0.0);
  startWorkers();  // here rather than in a step: starting a thread allocates
}

Eigen::Vector3d MechanicalSystem::pinPosition(int k, double t) const {
  return pins_[k].anchor + swing_.at(t).d;
}

void MechanicalSystem::forces(ConstPoints x, ConstPoints v, double t, Points f) const {
  evaluate(x, v, t, f, nullptr);
}

void MechanicalSystem::forcesAndJacobians(ConstPoints x, ConstPoints v, double t, Points f,
                                          ForceJacobian& J) const {
  evaluate(x, v, t, f, nullptr, &J);
}

void MechanicalSystem::evaluate(ConstPoints x, ConstPoints v, double t, Points f, double* dxdt,
                                ForceJacobian* J) const {
  const int n = static_cast<int>(x.cols());
  bool allSplit = true;
  for (const auto& effect : effects_) allSplit = allSplit && effect->splitsByParticle();
  // With every effect splitting, a = M⁻¹F is taken range by range, while the forces are in
  // the cache.
  const bool scaleInRanges = dxdt && allSplit;
  const double* w = inverseMass_.data();
  // Particles [begin, end): dx/dt = v; F = the effects that split, in list order; a = M⁻¹F.
  auto range = [&](int begin, int end) {
    if (dxdt) std::copy(v.data() + 3 * begin, v.data() + 3 * end, dxdt + 3 * begin);
    std::fill(f.data() + 3 * begin, f.data() + 3 * end, 0.0);
    for (const auto& effect : effects_)
      if (effect->splitsByParticle()) effect->addRangeForces(x, v, t, f, begin, end);
    if (scaleInRanges) scaleByInverseMass(f.data(), w, begin, end);
  };
  const int grain = grainFor(n, kMinParticlesPerBlock);
  parallelFor(n, grain, range);
  // The effects that do not split, on every particle (with J, each with its Jacobians).
  for (const auto& effect : effects_)
    if (!effect->splitsByParticle()) {
      if (J)
        effect->addForcesAndJacobians(x, v, t, f, *J);
      else
        effect->addForces(x, v, t, f);
    }
  if (dxdt && !scaleInRanges) scaleByInverseMass(f.data(), w, 0, n);
  if (!J) return;
  // The Jacobians of the effects that split: by rows over the threads (J's combined form, when
  // every such effect has the range form), else on this thread.
  bool byRows = J->form() == JacobianForm::kCombined && J->hasCombination();
  for (const auto& effect : effects_)
    byRows = byRows && (!effect->splitsByParticle() || effect->splitsJacobiansByParticle());
  if (!byRows) {
    for (const auto& effect : effects_)
      if (effect->splitsByParticle()) effect->addJacobians(x, v, t, *J);
    return;
  }
  // Each block of rows takes every effect in list order: a block gets its terms in the order
  // one thread gives them.
  auto rows = [&](int begin, int end) {
    for (const auto& effect : effects_)
      if (effect->splitsByParticle()) effect->addRangeJacobians(x, v, t, *J, begin, end);
  };
  parallelFor(n, grain, rows);
}

void MechanicalSystem::addForceJacobians(ConstPoints x, ConstPoints v, double t,
                                         ForceJacobian& J) const {
  for (const auto& effect : effects_) effect->addJacobians(x, v, t, J);
}

void MechanicalSystem::evalF(const State& X, double t, State& dXdt) const {
  const ConstPoints x = positions(X);
  const ConstPoints v = velocities(X);
  if (dXdt.size() != X.size()) dXdt.resize(X.size());
  Points dx = positions(dXdt);
  Points dv = velocities(dXdt);
  // dx/dt = v, dv/dt = M⁻¹ F(x, v, t); the forces are summed in place in the velocity block.
  evaluate(x, v, t, dv, dx.data());
  // Pinned particles (inverse mass 0) follow x_p(t) = anchor + d(t).
  if (!pins_.empty()) {
    const PinOffset o = swing_.at(t);
    for (const Pin& p : pins_) {
      dx.col(p.particle) = o.v;
      dv.col(p.particle) = o.a;
    }
  }
  // dv/dt += M⁻¹ Jᵀ λ, the force that holds the rigid constraints, last: it cancels what the
  // accelerations above would do to C.
  if (!rigid_->empty()) rigid_->addForces(x, v, inverseMass_, dv);
}

void MechanicalSystem::project(State& X, const State& start, double t, double h) const {
  Points x = positions(X);
  Points v = velocities(X);
  const ConstPoints x0 = start.size() == X.size() ? positions(start) : ConstPoints(nullptr, 3, 0);
  // The pins on their prescribed path first, so that the constraints measure from where they
  // are (a strain-limited spring to a pin, a rod to it), and again after them, for any
  // constraint that moved a pinned particle.
  const PinOffset o = swing_.at(t);
  auto placePins = [&] {
    for (const Pin& p : pins_) {
      x.col(p.particle) = p.anchor + o.d;
      v.col(p.particle) = o.v;
    }
  };
  placePins();
  for (const auto& c : projections_) c->project(x, v, x0, t, h);
  placePins();
}

std::optional<std::string> MechanicalSystem::findDivergence(const State& X) const {
  if (auto why = ParticleSystem::findDivergence(X)) return why;
  const ConstPoints x = positions(X);
  for (const auto& effect : effects_)
    if (auto why = effect->findDivergence(x)) return why;
  if (!rigid_->empty()) return rigid_->findDivergence(x, inverseMass_);
  return std::nullopt;
}

double MechanicalSystem::energy(const State& X, double t) const {
  return kineticEnergy(X) + potentialEnergy(positions(X), t);
}

double MechanicalSystem::kineticEnergy(const State& X) const {
  const ConstPoints v = velocities(X);
  double e = 0.0;
  for (int i = 0; i < particleCount(); ++i)
    if (inverseMass_[i] != 0.0) e += 0.5 * mass_[i] * v.col(i).squaredNorm();
  return e;
}

double MechanicalSystem::potentialEnergy(ConstPoints x, double t) const {
  double u = 0.0;
  for (const auto& effect : effects_) u += effect->potentialEnergy(x, t);
  return u;
}

Eigen::Matrix3Xd MechanicalSystem::particlePositions(const State& X) const { return positions(X); }

void MechanicalSystem::geometry(const State& X, Geometry& out) const {
  out.points = positions(X);
  out.pinned.assign(particleCount(), false);
  for (const Pin& p : pins_) out.pinned[p.particle] = true;
  out.segments.clear();
  for (const auto& effect : effects_) {
    if (const auto* springs = dynamic_cast<const Springs*>(effect.get()))
      for (int s = 0; s < springs->size(); ++s)
        out.segments.push_back({springs->first(s), springs->second(s), springs->kind(s)});
  }
  out.spheres.clear();
  out.floorHeight.reset();
  out.guides.clear();
  out.anchors.clear();
  for (const auto& c : projections_) c->describe(out);
  rigid_->draw(positions(X), out);
  out.triangles = triangles_;
  if (triangles_.empty())
    out.normals.resize(3, 0);
  else
    computeVertexNormals(out.points, out.triangles, out.normals);
}

void MechanicalSystem::reset() {
  swing_.clear();
  rigid_->restart();
  ParticleSystem::reset();
}

}  // namespace a3
