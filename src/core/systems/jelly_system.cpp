#include "systems/jelly_system.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "a3/system_type.h"
#include "forces/gravity.h"
#include "forces/springs.h"
#include "forces/viscous_drag.h"
#include "systems/lattice_springs_effect.h"

namespace a3 {

int JellySystem::structuralCount(int a, int b, int c) {
  return (a - 1) * b * c + a * (b - 1) * c + a * b * (c - 1);
}
int JellySystem::shearCount(int a, int b, int c) {
  return 2 * ((a - 1) * (b - 1) * c + (a - 1) * b * (c - 1) + a * (b - 1) * (c - 1)) +
         4 * (a - 1) * (b - 1) * (c - 1);
}
int JellySystem::flexCount(int a, int b, int c) {
  return (a - 2) * b * c + a * (b - 2) * c + a * b * (c - 2);
}

JellySystem::JellySystem(const JellyParams& p) : MechanicalSystem("jelly"), params_(p) {
  if (p.a < 2 || p.b < 2 || p.c < 2) throw std::invalid_argument("a jelly needs a, b, c >= 2");
  for (int i = 0; i < p.a; ++i)
    for (int j = 0; j < p.b; ++j)
      for (int k = 0; k < p.c; ++k)
        addParticle(p.origin + p.spacing * Eigen::Vector3d(i, j, k), p.mass);

  if (p.gravity != 0)
    addEffect(std::make_unique<Gravity>(masses(), Eigen::Vector3d(0, -p.gravity, 0)));
  if (p.drag > 0) addEffect(std::make_unique<ViscousDrag>(p.drag));

  auto springs = std::make_unique<Springs>();
  auto link = [&](int i, int j, int k, int di, int dj, int dk, double stiffness, SpringKind kind) {
    const int i1 = i + di, j1 = j + dj, k1 = k + dk;
    if (stiffness == 0 || i1 < 0 || i1 >= p.a || j1 < 0 || j1 >= p.b || k1 < 0 || k1 >= p.c) return;
    // r = s · spacing · |(di, dj, dk)|, from the grid rather than from the rounded positions:
    // the same bits for every spring of an offset, so the springs' runs are uniform.
    const double rest =
        p.restLengthScale * p.spacing * std::sqrt(double(di * di + dj * dj + dk * dk));
    springs->add(indexOf(i, j, k), indexOf(i1, j1, k1), rest, stiffness, kind,
                 p.damping * stiffness);
  };
  for (int i = 0; i < p.a; ++i) {
    for (int j = 0; j < p.b; ++j) {
      for (int k = 0; k < p.c; ++k) {
        // Each unordered pair once: the offset's first non-zero component is positive.
        for (const auto& d :
             {Eigen::Vector3i(1, 0, 0), Eigen::Vector3i(0, 1, 0), Eigen::Vector3i(0, 0, 1)}) {
          link(i, j, k, d.x(), d.y(), d.z(), p.kStructural, SpringKind::kStructural);
          link(i, j, k, 2 * d.x(), 2 * d.y(), 2 * d.z(), p.kFlex, SpringKind::kFlex);
        }
        for (const auto& d :
             {Eigen::Vector3i(1, 1, 0), Eigen::Vector3i(1, -1, 0), Eigen::Vector3i(1, 0, 1),
              Eigen::Vector3i(1, 0, -1), Eigen::Vector3i(0, 1, 1), Eigen::Vector3i(0, 1, -1),
              Eigen::Vector3i(1, 1, 1), Eigen::Vector3i(1, 1, -1), Eigen::Vector3i(1, -1, 1),
              Eigen::Vector3i(1, -1, -1)})
          link(i, j, k, d.x(), d.y(), d.z(), p.kShear, SpringKind::kShear);
      }
    }
  }
  if (springs->size() > 0) addEffect(std::move(springs));

  // The six faces, two triangles per quad, each turned so that its normal points outward.
  std::vector<Eigen::Vector3i> triangles;
  const Eigen::Vector3d centre =
      p.origin + 0.5 * p.spacing * Eigen::Vector3d(p.a - 1, p.b - 1, p.c - 1);
  auto addQuad = [&](int q00, int q10, int q11, int q01) {
    for (Eigen::Vector3i t : {Eigen::Vector3i(q00, q10, q11), Eigen::Vector3i(q00, q11, q01)}) {
      const Eigen::Vector3d x0 = initialPosition(t[0]);
      const Eigen::Vector3d n = (initialPosition(t[1]) - x0).cross(initialPosition(t[2]) - x0);
      if (n.dot(x0 - centre) < 0) std::swap(t[1], t[2]);
      triangles.push_back(t);
    }
  };
  const int n[3] = {p.a, p.b, p.c};
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    for (int side : {0, n[axis] - 1}) {
      for (int s = 0; s + 1 < n[u]; ++s) {
        for (int r = 0; r + 1 < n[w]; ++r) {
          auto at = [&](int du, int dw) {
            int ijk[3];
            ijk[axis] = side;
            ijk[u] = s + du;
            ijk[w] = r + dw;
            return indexOf(ijk[0], ijk[1], ijk[2]);
          };
          addQuad(at(0, 0), at(1, 0), at(1, 1), at(0, 1));
        }
      }
    }
  }
  setSurface(std::move(triangles));
  finalize();
}

const SystemType& jellySystemType() {
  static const SystemType type{
      "jelly",
      "a 3-D lattice of particles and springs",
      typeid(JellyParams),
      [] { return std::any(JellyParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& p = paramsOf<JellyParams>(a);
        f.integer("a", p.a, 2, 64);
        f.integer("b", p.b, 2, 64);
        f.integer("c", p.c, 2, 64);
        f.length("spacing", p.spacing);
        f.mass("mass", p.mass);
        f.point("origin", p.origin);
      },
      [](std::any& a) {
        auto& p = paramsOf<JellyParams>(a);
        return std::vector<SystemEffect>{gravityEffect(p.gravity),
                                         dragEffect(p.drag, JellyParams{}.drag),
                                         latticeSpringsEffect(p)};
      },
      [](const std::any& a) -> std::unique_ptr<ParticleSystem> {
        return std::make_unique<JellySystem>(paramsOf<JellyParams>(a));
      },
      [](const std::any& a) {
        const auto& p = paramsOf<JellyParams>(a);
        return long(p.a) * p.b * p.c;
      },
      true,
      false,
  };
  return type;
}

}  // namespace a3
