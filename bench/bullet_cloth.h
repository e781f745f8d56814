#pragma once
// Bullet's soft-body cloth (Debian's libbullet-dev, single precision) laid out as a3's default
// cloth: an n × n patch of side 2, flat at height 1, pinned at the two corners of row 0, total
// mass 1, gravity 9.8. The peer of a3-bullet-peer; only that benchmark links Bullet.
//
// Bullet's soft body is position-based dynamics (Müller et al. 2007). One step of length h:
//   v ← v + h g,  x_prev ← x,  x ← x + h v                                     (predict)
//   `positionIterations` Gauss-Seidel sweeps over the links, one link after another, each
//   moving the link's ends along d = x_b - x_a in proportion to their inverse masses until
//   |d| is back at its rest length r (to first order in the stretch, with kLST = 1)  (project)
//   v ← (1 - kDP) (x - x_prev) / h                                             (velocities)
// so the links are as stiff as the sweeps make them: with too few sweeps for the grid, the
// stretch of a step is only partly undone, and the finer the grid, the more sweeps it needs.

#include <BulletSoftBody/btSoftBodyHelpers.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>
#include <BulletSoftBody/btSoftRigidDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace a3::bench {

/// The shape of a cloth at one instant, for comparing simulators.
struct ClothShape {
  double strain = 0;    ///< the largest |d| / r - 1 of the measured links or springs
  double lowest = 0;    ///< the smallest height y of a particle
  double farthest = 0;  ///< the largest distance of a particle from where it started
  bool finite = true;   ///< every coordinate finite
};

/// Bullet's cloth with its default configuration (kLST = 1, kDP = 0, no drag, piterations = 1)
/// but for the number of position iterations and collisions off (there is nothing to collide
/// with, and a3's cloth does not collide with itself either).
class BulletCloth {
 public:
  BulletCloth(int n, int positionIterations) {
    const btVector3 gravity(0, -9.8, 0);
    world_.setGravity(gravity);  // rigid bodies (none)
    btSoftBodyWorldInfo& info = world_.getWorldInfo();
    info.m_gravity = gravity;  // soft bodies
    // Corners 00, 10, 01, 11: node (column j, row i) at (-1 + 2j/(n-1), 1, 2i/(n-1)), the
    // same place and index i n + j as a3's particle (i, j). One diagonal link per cell.
    cloth_.reset(btSoftBodyHelpers::CreatePatch(info, btVector3(-1, 1, 0), btVector3(1, 1, 0),
                                                btVector3(-1, 1, 2), btVector3(1, 1, 2), n, n,
                                                /*fixeds=*/0, /*gendiags=*/true));
    // Links between nodes two links apart, with the default material.
    cloth_->generateBendingConstraints(2);
    // Every node 1 / n², as a3's particles; then the two corners of row 0 fixed (mass 0).
    cloth_->setTotalMass(1);
    cloth_->setMass(0, 0);
    cloth_->setMass(n - 1, 0);
    cloth_->m_cfg.piterations = positionIterations;
    cloth_->m_cfg.collisions = 0;
    world_.addSoftBody(cloth_.get());
    for (int k = 0; k < cloth_->m_nodes.size(); ++k) start_.push_back(cloth_->m_nodes[k].m_x);
  }
  ~BulletCloth() { world_.removeSoftBody(cloth_.get()); }
  BulletCloth(const BulletCloth&) = delete;
  BulletCloth& operator=(const BulletCloth&) = delete;

  /// One step of exactly h (no sub-steps, no interpolation).
  void step(double h) { world_.stepSimulation(static_cast<btScalar>(h), 0); }

  /// The largest strain over every link (structural, diagonal and bending) and the lowest node.
  ClothShape shape() const {
    ClothShape s;
    s.lowest = HUGE_VAL;
    for (int k = 0; k < cloth_->m_nodes.size(); ++k) {
      const btVector3& x = cloth_->m_nodes[k].m_x;
      for (int c = 0; c < 3; ++c) s.finite = s.finite && std::isfinite(x[c]);
      s.lowest = std::min(s.lowest, static_cast<double>(x.y()));
      s.farthest = std::max(s.farthest, static_cast<double>((x - start_[k]).length()));
    }
    for (int k = 0; k < cloth_->m_links.size(); ++k) {
      const btSoftBody::Link& l = cloth_->m_links[k];
      const double length = (l.m_n[1]->m_x - l.m_n[0]->m_x).length();
      s.strain = std::max(s.strain, length / l.m_rl - 1);
    }
    return s;
  }

  int links() const { return cloth_->m_links.size(); }
  const btSoftBody& body() const { return *cloth_; }

 private:
  // Declared in the order the world needs them, so destroyed in the reverse one.
  btSoftBodyRigidBodyCollisionConfiguration collision_;
  btCollisionDispatcher dispatcher_{&collision_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btSoftRigidDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &collision_};
  std::unique_ptr<btSoftBody> cloth_;
  std::vector<btVector3> start_;
};

}  // namespace a3::bench
