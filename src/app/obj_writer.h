#pragma once
// Wavefront OBJ export of one frame: positions, normals, (u, v) coordinates and faces.

#include <Eigen/Core>
#include <string>

#include "a3/geometry.h"

namespace a3::app {

/// Writes g as an OBJ file, whole or not at all (io::OutputFile): one `v x y z` per point,
/// `vn` per point when g has normals, `vt u v` per point when uv is given, then a face
/// `f a/a/a b/b/b c/c/c` per triangle (1-based, the point's own normal and coordinates), or,
/// without triangles, a line `l i j` per segment. Throws io::OutputError when it cannot.
void writeObj(const std::string& path, const Geometry& g, const Eigen::Matrix2Xd* uv);

}  // namespace a3::app
