#pragma once
// Self-collision of a triangle mesh (the cloth): a projection after each step that keeps every
// vertex at least a thickness away from the triangles it does not belong to, every edge from
// the edges it shares no vertex with, and lets no vertex or edge pass through the surface over
// the step.

#include <array>
#include <mutex>
#include <vector>

#include "a3/projection.h"
#include "projections/spatial_hash.h"
#include "projections/surface_patches.h"

namespace a3 {

struct EffectType;

struct SelfCollisionParams {
  double thickness = 0.02;  ///< the distance kept between non-adjacent parts of the surface
  int passes = 4;           ///< rounds of continuous collision response before the fallback
  /// Skip the patches that cannot touch themselves (surface_patches.h). Not in scene files:
  /// off only to measure what it saves, or to check that it changes nothing.
  bool cull = true;
};

/// After each step (method in self_collision.cpp):
///  1. proximity: each vertex–triangle and edge–edge pair (adjacent ones excluded) closer than
///     the thickness is pushed apart to it along their separation, the correction and an
///     inelastic impulse on their approaching normal velocity shared by inverse masses and
///     barycentric weights (linear momentum is kept exactly);
///  2. continuous detection over the step (start → end, linear motion): every pair that becomes
///     coplanar in contact during the step is moved apart along the contact normal and its
///     approaching velocity removed, for up to `passes` rounds. The proximity pass looks at
///     the same candidates: when it pushes nothing it has also been the first round;
///  3. impact zones, simplified: the vertices of pairs that still cross go back to where the
///     step began and all such vertices take their common mass-weighted mean velocity (momentum
///     kept), until no pair crosses. A surface that began the step free of intersections ends it
///     free of them.
/// Pinned particles (inverse mass 0) never move. Each pass first culls by normal cones
/// (surface_patches.h): only elements of patches that may touch themselves or each other go
/// into the broad phase, a spatial hash (spatial_hash.h). Both are sized at construction: no
/// allocation in a step. Projections of one object run one at a time.
class SelfCollision final : public Projection {
 public:
  SelfCollision(const std::vector<Eigen::Vector3i>& triangles, const Eigen::VectorXd& inverseMasses,
                const SelfCollisionParams& p);
  std::string_view name() const override { return "self-collision"; }
  void project(Points x, Points v, ConstPoints start, double t, double h) const override;
  /// The largest depth thickness − d of a vertex within the thickness of a non-adjacent
  /// triangle, 0 when there is none.
  double violation(ConstPoints x) const override;
  /// Every vertex within the thickness (and 1e-6 of it, for round-off) of a triangle it is not
  /// a corner of, at the vertex, with the normal from the triangle's nearest point to it.
  void describeContacts(ConstPoints x, std::vector<Contact>& out) const override;
  const SelfCollisionParams& params() const { return p_; }

  /// What the last projection did: pairs pushed apart, impacts answered, vertices frozen,
  /// passes over the candidate pairs, the surface's patches the first pass tested (of
  /// `patches`), and the candidate pairs.
  struct Stats {
    int proximity = 0;
    int impacts = 0;
    int frozen = 0;
    int passes = 0;
    int activePatches = 0;
    int patches = 0;
    long candidates = 0;      ///< pairs taken to the exact tests, over every pass
    long scanned = 0;         ///< entries of the hashes looked at, over every pass
    bool overloaded = false;  ///< the projection met more candidates than a sane cloth has: gave up
  };
  Stats lastStats() const;

  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  const std::vector<Eigen::Vector3i>& triangles() const { return triangles_; }

 private:
  /// Boxes of each vertex, edge and triangle over the positions a and b (their union), grown
  /// by `pad` on each side; returns the cell side for the hashes (the largest extent).
  double makeBoxes(ConstPoints a, ConstPoints b, double pad) const;
  /// kProximity: pushes the pairs closer than the thickness at the end apart and, given a
  /// start, looks for impacts over start → x among the same candidates; kImpact: one round of
  /// continuous detection, answering each impact; kFreeze: the same, freezing its vertices
  /// instead. Returns the impacts found.
  enum class Mode { kProximity, kImpact, kFreeze };
  int pass(Points x, Points v, ConstPoints start, Mode mode) const;
  /// The broad phase of a pass over positions a → b: the boxes grown by `pad`, culled, the start
  /// normals (given a start, a), the hashes built. False when no patch can touch anything.
  bool broadPhase(ConstPoints a, ConstPoints b, bool haveStart, double pad) const;
  /// Empties the boxes of the elements of patches that can touch nothing (surface_patches.h);
  /// false when that is every patch.
  bool cull(ConstPoints a, ConstPoints b) const;
  /// startNormals_ of the triangles a pass may test, each computed once a projection.
  void updateStartNormals(ConstPoints start) const;
  /// Impact zones: rounds of kFreeze until no pair crosses or none more can be frozen, then
  /// the frozen particles' common mean velocity.
  void impactZones(Points x, Points v, ConstPoints start) const;
  /// The narrow phase of one pass: proximity and continuous tests of the candidate pairs, and
  /// their state (self_collision.cpp).
  class Pass;

  SelfCollisionParams p_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<std::array<int, 2>> edges_;
  Eigen::VectorXd w_;  ///< inverse masses
  // Scratch, sized at construction, guarded by mutex_.
  mutable std::mutex mutex_;
  mutable SurfacePatches patches_;
  mutable SpatialHash triangleHash_, edgeHash_;
  mutable std::vector<SpatialHash::Box> vertexBoxes_, edgeBoxes_, triangleBoxes_;
  mutable std::vector<Eigen::Vector3d>
      startNormals_;                              ///< unit normals of the triangles at the start
  mutable std::vector<long> normalOfProjection_;  ///< the projection each normal was made in
  mutable long projection_ = 0;                   ///< projections begun
  mutable std::vector<char> frozen_;
  mutable Stats stats_;
};

/// Self-collision as scene files spell it ({"type": "selfCollision", "thickness": 0.02}).
const EffectType& selfCollisionEffectType();

}  // namespace a3
