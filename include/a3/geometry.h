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
};

/// Area-weighted vertex normals of a triangle mesh: n_v = normalize(Σ_faces (b-a)×(c-a)).
/// A vertex that touches no triangle (or only degenerate ones) gets the zero vector.
void computeVertexNormals(const Eigen::Matrix3Xd& points,
                          const std::vector<Eigen::Vector3i>& triangles, Eigen::Matrix3Xd& normals);

}  // namespace a3
