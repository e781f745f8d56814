#pragma once
// What a system shows: points, segments and triangles. Plain data, no GL.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "a3/spring_kind.h"

namespace a3 {

struct Segment {
  int i = 0;
  int j = 0;
  SpringKind kind = SpringKind::kOther;
};

/// A sphere to draw (a collider of the scene).
struct SphereShape {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 1.0;
};

/// A particle touching a collider: where it is, and the collider's outward unit normal there.
struct Contact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
};

/// The debug overlays a front end may ask for (a bit each; describeOverlays fills their data).
enum Overlay : unsigned {
  kStrainOverlay = 1u << 0,    ///< the cloth coloured by the stretch of its springs
  kContactOverlay = 1u << 1,   ///< the colliders' contacts and their normals
  kForceOverlay = 1u << 2,     ///< the rigid constraints' forces Jᵀλ
  kVelocityOverlay = 1u << 3,  ///< the particles' velocities
};

/// What the debug overlays show, filled only for the overlays asked for (each empty otherwise).
struct OverlayData {
  /// Per particle: the largest stretch |d|/r - 1 of the springs at it but flex springs (0 when
  /// they are all compressed or there are none).
  Eigen::VectorXd strain;
  double strainScale = 0.1;  ///< the stretch drawn red: the scene's strain limit, else 10%
  std::vector<Contact> contacts;
  Eigen::Matrix3Xd constraintForces;  ///< per particle Jᵀλ (N); no columns without constraints
  Eigen::Matrix3Xd velocities;        ///< per particle (m/s)
};

struct Geometry {
  Eigen::Matrix3Xd points;                 ///< one column per particle
  std::vector<bool> pinned;                ///< per particle: held by a pin
  std::vector<Segment> segments;           ///< springs and other links between points
  std::vector<Eigen::Vector3i> triangles;  ///< a surface over the points (cloth), may be empty
  Eigen::Matrix3Xd normals;                ///< per-point unit normals when triangles exist
  std::vector<SphereShape> spheres;        ///< colliders to draw
  std::optional<double> floorHeight;       ///< y of the floor collider, when the scene has one
  /// Lines that join no two particles (a bead's wire, a rod to a fixed point): line k runs
  /// from guides[2k] to guides[2k + 1].
  std::vector<Eigen::Vector3d> guides;
  /// Fixed points a constraint holds particles to (a rod's anchor), marked where they are.
  std::vector<Eigen::Vector3d> anchors;
  OverlayData overlays;  ///< the debug overlays' data (system/overlays.h), when asked for
};

/// Area-weighted vertex normals of a triangle mesh: n_v = normalize(Σ_faces (b-a)×(c-a)).
/// A vertex that touches no triangle (or only degenerate ones) gets the zero vector.
void computeVertexNormals(const Eigen::Matrix3Xd& points,
                          const std::vector<Eigen::Vector3i>& triangles, Eigen::Matrix3Xd& normals);

}  // namespace a3
