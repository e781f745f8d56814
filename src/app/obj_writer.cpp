#include "obj_writer.h"

#include <cstdio>

#include "output_file.h"

namespace a3::app {

void writeObj(const std::string& path, const Geometry& g, const Eigen::Matrix2Xd* uv) {
  io::OutputFile file(path, "OBJ file");
  std::FILE* out = file.stream();
  const Eigen::Index n = g.points.cols();
  const bool normals = !g.triangles.empty() && g.normals.cols() == n;
  const bool coords = uv && uv->cols() == n;
  std::fprintf(out, "# a3: %ld points, %zu triangles\n", long(n), g.triangles.size());
  // %.9g: a float's worth of digits, enough for any viewer; the CSV keeps full precision.
  for (Eigen::Index i = 0; i < n; ++i)
    std::fprintf(out, "v %.9g %.9g %.9g\n", g.points(0, i), g.points(1, i), g.points(2, i));
  if (normals)
    for (Eigen::Index i = 0; i < n; ++i)
      std::fprintf(out, "vn %.6f %.6f %.6f\n", g.normals(0, i), g.normals(1, i), g.normals(2, i));
  if (coords)
    for (Eigen::Index i = 0; i < n; ++i)
      std::fprintf(out, "vt %.6f %.6f\n", (*uv)(0, i), (*uv)(1, i));
  for (const Eigen::Vector3i& t : g.triangles) {
    std::fputc('f', out);
    for (int k = 0; k < 3; ++k) {
      const int v = t[k] + 1;
      if (normals && coords)
        std::fprintf(out, " %d/%d/%d", v, v, v);
      else if (normals)
        std::fprintf(out, " %d//%d", v, v);
      else if (coords)
        std::fprintf(out, " %d/%d", v, v);
      else
        std::fprintf(out, " %d", v);
    }
    std::fputc('\n', out);
  }
  if (g.triangles.empty())
    for (const Segment& s : g.segments) std::fprintf(out, "l %d %d\n", s.i + 1, s.j + 1);
  file.commit();
}

}  // namespace a3::app
