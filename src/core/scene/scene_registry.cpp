#include "scene/scene_registry.h"

#include <algorithm>

#include "constraints/rod_constraint.h"
#include "forces/wind.h"
#include "projections/floor_collider.h"
#include "projections/self_collision.h"
#include "projections/sphere_collider.h"
#include "scene/scene_builder.h"
#include "systems/chain_system.h"
#include "systems/cloth_system.h"
#include "systems/constrained_systems.h"
#include "systems/jelly_system.h"
#include "systems/pendulum_system.h"
#include "systems/simple_system.h"

namespace a3 {

namespace {

int clothSize(const SceneOptions& o) { return o.clothSize.value_or(15); }

/// Self-collision for cloth p, listed last so that nothing after it moves the cloth within a
/// step. The thickness is a seventh of the grid spacing (0.02 at n = 15): below the
/// spacing / sqrt 2 of a vertex from the nearest triangle it is no corner of, so that the flat
/// cloth is not in contact with itself.
SelfCollisionParams selfCollisionFor(const ClothParams& p) {
  SelfCollisionParams collision;
  collision.thickness = 0.14 * p.width / (p.n - 1);
  return collision;
}

CameraSpec camera(const Eigen::Vector3d& target, double distance, double yaw, double pitch) {
  CameraSpec c;
  c.target = target;
  c.distance = distance;
  c.yaw = yaw;
  c.pitch = pitch;
  return c;
}

SceneSpec simpleScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "simple";
  s.description = "one particle circling the origin: f(X) = (-y, x, 0)";
  s.system = SimpleParams{};
  s.camera = camera({0, 0, 0}, 4.0, 0.0, 10.0);
  s.solver = 'r';
  s.stepSize = 0.05;
  return s;
}

SceneSpec pendulumScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "pendulum";
  s.description = "a particle on a spring under gravity and drag";
  s.system = PendulumParams{};
  s.camera = camera({0, 0.3, 0}, 4.0, 0.0, 15.0);
  return s;
}

SceneSpec chainScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "chain";
  s.description = "four particles joined by springs, one end fixed";
  s.system = ChainParams{};
  s.camera = camera({0.2, 0, 0}, 5.0, 0.0, 10.0);
  return s;
}

SceneSpec clothScene(const SceneOptions& o) {
  SceneSpec s;
  s.name = "cloth";
  s.description = "a mass-spring cloth pinned at two corners";
  ClothParams p;
  p.n = clothSize(o);
  s.system = p;
  s.camera = camera({0, 0, 0}, 5.0, 30.0, 15.0);
  // Measured at n = 15 over 10 s with the swing on (make stability); the stability suite
  // checks each against runs at 0.8 and 1.5 times it. Symplectic Euler has no such limit:
  // with the strain limit taking back what a step stretches, it holds at every step tried up
  // to 0.47 s, is lost at 0.51 and holds again from 0.55 to 0.87 (docs/stability.md).
  if (p.n == 15) s.stableSteps = {{'e', 0.0185}, {'t', 0.0174}, {'r', 0.0342}};
  return s;
}

SceneSpec clothProvotScene(const SceneOptions& o) {
  SceneSpec s = clothScene(o);
  s.name = "cloth-provot";
  s.description =
      "the default cloth with Provot's strain limit held exactly: no spring beyond 5% after a step";
  s.system.get_if<ClothParams>()->strainLimit->exact = true;
  // Its exact stage starts from the plain sweeps, without tethers or Chebyshev's acceleration
  // (see StrainLimitParams).
  s.system.get_if<ClothParams>()->strainLimit->tethers = false;
  s.system.get_if<ClothParams>()->strainLimit->chebyshev = 0.0;
  // The default cloth's without tethers (make stability before them), which hold here too.
  if (!s.stableSteps.empty())
    s.stableSteps = {{'e', 0.018}, {'t', 0.017}, {'r', 0.034}, {'v', 0.082}};
  return s;
}

SceneSpec flagScene(const SceneOptions& o) {
  SceneSpec s;
  s.name = "flag";
  s.description = "a cloth pinned along one side, in the wind";
  ClothParams p;
  p.n = clothSize(o);
  p.plane = ClothPlane::kVertical;
  p.origin = Eigen::Vector3d(-1, 1, 0);
  std::vector<std::array<int, 2>> pole;
  for (int i = 0; i < p.n; ++i) pole.push_back({i, 0});
  p.pins = pole;
  s.system = p;
  WindParams w;
  w.direction = Eigen::Vector3d(1, 0, 0.3);
  w.speed = 8.0;
  w.gust = 0.6;
  w.friction = 0.2;
  s.add(w);
  // Whipping in the gusts it folds through itself within 4 s without it (step 314 of RK4 at
  // its step): the heap's self-collision.
  s.add(selfCollisionFor(p));
  s.camera = camera({0, 0, 0}, 5.0, 35.0, 10.0);
  return s;
}

SceneSpec drapeScene(const SceneOptions& o) {
  SceneSpec s;
  s.name = "drape";
  s.description = "a cloth falling onto a sphere and the floor";
  ClothParams p;
  p.n = clothSize(o);
  p.origin = Eigen::Vector3d(-1, 1, -1);
  p.pins = std::vector<std::array<int, 2>>{};
  s.system = p;
  // Friction μ = 0.5 holds the cloth where it lands: without it, any asymmetry (round-off
  // after ~20 s, a cloth dropped off-centre, the sphere moved) lets it slide off.
  s.add(SphereParams{Eigen::Vector3d(0, 0, 0), 0.5, 0.03, 0.5});
  s.add(FloorParams{-0.5, 0.5});
  // Its corners fold onto themselves as they fall past the sphere: without self-collision up
  // to 20 pairs of its triangles intersect in the first 10 s.
  s.add(selfCollisionFor(p));
  s.camera = camera({0, 0, 0}, 4.5, 30.0, 25.0);
  return s;
}

SceneSpec heapScene(const SceneOptions& o) {
  SceneSpec s;
  s.name = "heap";
  s.description = "a cloth dropped edge-on onto the floor, folding onto itself";
  ClothParams p;
  p.n = clothSize(o);
  // Upright, leaning 2 degrees, its lower edge 2 m above the floor: it lands on that edge and
  // the rest, still falling, buckles and folds onto itself.
  p.plane = ClothPlane::kVertical;
  p.tilt = 2.0;
  p.origin = Eigen::Vector3d(-1, 3.5, 0);
  p.pins = std::vector<std::array<int, 2>>{};
  s.system = p;
  s.add(FloorParams{-0.5});
  s.add(selfCollisionFor(p));
  // From the floor to the cloth's top edge at the start (y = 3.5), so that the drop is seen
  // and the heap it lands in.
  s.camera = camera({0, 1.3, 0.3}, 6.0, 30.0, 18.0);
  s.solver = 'r';
  s.stepSize = 0.01;
  // Measured at n = 15 over 10 s (make stability's table of scenes in contact); the stability
  // suite checks each against runs at 0.8 and 1.5 times it. Symplectic Euler has no such
  // limit: it is lost at some steps from 0.047 s on and holds at others up to 0.112 s
  // (docs/stability.md).
  if (p.n == 15) s.stableSteps = {{'e', 0.0236}, {'t', 0.0194}, {'r', 0.0346}};
  return s;
}

SceneSpec jellyScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "jelly";
  s.description = "a wobbly 3-D lattice of particles dropped on the floor";
  s.system = JellyParams{};
  s.add(FloorParams{-0.5});
  s.camera = camera({0, 0, 0}, 4.5, 30.0, 20.0);
  s.solver = 'r';
  s.stepSize = 0.005;
  return s;
}

SceneSpec stiffClothScene(const SceneOptions& o) {
  SceneSpec s = clothScene(o);
  s.name = "stiff-cloth";
  s.description = "the first cloth with springs 100 times stiffer: a case for implicit Euler";
  ClothParams p = ClothParams::classic();
  p.n = clothSize(o);
  p.kStructural *= 100;
  p.kShear *= 100;
  p.kFlex *= 100;
  s.system = p;
  s.solver = 'i';
  s.stepSize = 1.0 / 30.0;
  s.stableSteps.clear();
  if (p.n == 15) s.stableSteps = {{'e', 6.1e-6}, {'t', 1.7e-4}, {'r', 1.35e-3}, {'v', 8.6e-4}};
  return s;
}

SceneSpec beadScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "bead";
  s.description = "a bead on a circular wire under gravity (Witkin's constrained dynamics)";
  s.system = BeadParams{};
  s.camera = camera({0, 1, 0}, 4.0, 0.0, 10.0);
  return s;
}

SceneSpec rodPendulumScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "rod-pendulum";
  s.description = "a pendulum whose rod is a constraint, not a stiff spring";
  s.system = RodPendulumParams{};
  s.camera = camera({0, 0.5, 0}, 4.0, 0.0, 10.0);
  return s;
}

SceneSpec doublePendulumScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "double-pendulum";
  s.description = "two rigid rods, released level with the anchor: chaotic";
  s.system = DoublePendulumParams{};
  s.camera = camera({0, 0, 0}, 6.0, 0.0, 5.0);
  return s;
}

SceneSpec rodChainScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "rod-chain";
  s.description = "the assignment's four-particle chain with rigid rods instead of springs";
  s.system = RodChainParams{};
  s.camera = camera({0.5, 0, 0}, 5.0, 0.0, 10.0);
  return s;
}

SceneSpec ropeScene(const SceneOptions&) {
  SceneSpec s;
  s.name = "rope";
  s.description = "a chain of 30 rigid rods that falls and hangs like a rope";
  s.system = RodChainParams::rope();
  s.camera = camera({0.3, 0.2, 0}, 4.5, 0.0, 10.0);
  s.stepSize = 0.005;
  // Its light, short links whip fast (make stability, 20 s swinging from 2 s to 10 s: e
  // 6.0e-5, t 1.8e-3, r 1.3e-2, v 5.5e-5). RK4 is quoted lower, at what holds 60 s with the
  // swing and the wind switched on and off (RK4 at 0.01 breaks a rod at 18 s).
  s.stableSteps = {{'e', 5.9e-5}, {'t', 1.7e-3}, {'r', 9.5e-3}, {'v', 5.4e-5}};
  return s;
}

SceneSpec clothOnRodsScene(const SceneOptions& o) {
  SceneSpec s;
  s.name = "cloth-on-rods";
  s.description = "the cloth hung by its two corners from rigid rods, a scene's constraints list";
  ClothParams p;
  p.n = clothSize(o);
  p.pins = std::vector<std::array<int, 2>>{};
  s.system = p;
  // Row 0's corners, particles 0 and n - 1, 0.6 below the two fixed points.
  s.addConstraint(RodParams{0, -1, p.origin + Eigen::Vector3d(0, 0.6, 0), 0.0});
  s.addConstraint(RodParams{p.n - 1, -1, p.origin + Eigen::Vector3d(p.width, 0.6, 0), 0.0});
  s.camera = camera({0, 0.3, 0}, 5.0, 30.0, 15.0);
  return s;
}

/// A triangle cloth's solver: implicit Euler at h = 1/60, and the explicit solvers' limits at
/// n = 15 over 10 s, the swing on from 2 s to 10 s (the stability suite checks each against
/// runs at 0.8 and 1.5 times it). The dampers' fastest decay rate sets them all, 2 / |λ| for
/// e, t and v and 2.785 / |λ| for RK4, whatever the scene's contacts and wind: the bisection
/// of stability_limits --triangles-only found, for cloth-bw, flag-bw and drape-bw, e 1.88e-4,
/// 1.93e-4, 1.88e-4; t 1.88e-4, 1.93e-4, 1.87e-4; r 2.62e-4, 2.67e-4, 2.60e-4; v 1.89e-4,
/// 1.92e-4, 1.90e-4.
/// Its sheet is stiff: block Jacobi's iterations grow with n (21, 54 and 114 a step hanging at
/// n = 15, 33 and 64) where multigrid's hardly do (7, 10, 16), but a multigrid iteration costs
/// five or six of block Jacobi's. Measured side by side (a3-cloth-models, hanging and
/// swinging), multigrid's step took 1.41 times block Jacobi's at n = 15, 1.00 times at 33 and
/// 0.88 times at 64 (0.73 to 0.81 times at 64 and 128 falling): the scenes take it from
/// n = kMultigridFrom on.
constexpr int kMultigridFrom = 48;

void stepAsTriangles(SceneSpec& s, int n) {
  s.solver = 'i';
  s.stepSize = 1.0 / 60.0;
  s.preconditioner =
      n >= kMultigridFrom ? Preconditioner::kMultigrid : Preconditioner::kBlockJacobi;
  s.stableSteps.clear();
  // x takes the triangles' force explicitly in each of its 20 substeps: stable at h = 0.003
  // (substeps of 1.5e-4) on the three triangle scenes over 10 s with the swing, not at 0.004.
  if (n == 15)
    s.stableSteps = {{'e', 1.85e-4}, {'t', 1.85e-4}, {'r', 2.55e-4}, {'v', 1.85e-4}, {'x', 3e-3}};
}

SceneSpec clothBwScene(const SceneOptions& o) {
  SceneSpec s = clothScene(o);
  s.name = "cloth-bw";
  s.description =
      "the cloth as Baraff and Witkin's triangles (stretch, shear, bend) instead of springs";
  ClothParams p;
  p.n = clothSize(o);
  s.system = withTriangles(p);
  stepAsTriangles(s, p.n);
  return s;
}

SceneSpec flagBwScene(const SceneOptions& o) {
  SceneSpec s = flagScene(o);
  s.name = "flag-bw";
  s.description = "the flag as Baraff and Witkin's triangles instead of springs";
  s.system = withTriangles(*s.system.get_if<ClothParams>());
  // The stiffer sheet of triangles does not fold through itself in the gusts (10 s without it:
  // tests/core/projections/self_collision_test.cpp), so it goes without the spring flag's
  // self-collision.
  s.remove<SelfCollisionParams>();
  stepAsTriangles(s, clothSize(o));
  return s;
}

SceneSpec drapeBwScene(const SceneOptions& o) {
  SceneSpec s = drapeScene(o);
  s.name = "drape-bw";
  s.description = "the drape as Baraff and Witkin's triangles instead of springs";
  s.system = withTriangles(*s.system.get_if<ClothParams>());
  stepAsTriangles(s, clothSize(o));
  return s;
}

template <SceneSpec (*Spec)(const SceneOptions&)>
Scene make(const SceneOptions& o) {
  return buildScene(Spec(o));
}

}  // namespace

const std::vector<SceneInfo>& scenes() {
  static const std::vector<SceneInfo> table = {
      {"simple", "one particle circling the origin", simpleScene, make<simpleScene>},
      {"pendulum", "a particle on a spring", pendulumScene, make<pendulumScene>},
      {"chain", "four particles on springs", chainScene, make<chainScene>},
      {"cloth", "a cloth pinned at two corners", clothScene, make<clothScene>},
      {"cloth-provot", "the cloth's strain limit held exactly", clothProvotScene,
       make<clothProvotScene>},
      {"flag", "a cloth on a pole in the wind", flagScene, make<flagScene>},
      {"drape", "a cloth falling on a sphere", drapeScene, make<drapeScene>},
      {"heap", "a cloth folding onto itself on the floor", heapScene, make<heapScene>},
      {"jelly", "a wobbly 3-D lattice on the floor", jellyScene, make<jellyScene>},
      {"stiff-cloth", "springs 100x stiffer (implicit Euler)", stiffClothScene,
       make<stiffClothScene>},
      {"cloth-bw", "triangles instead of springs (implicit Euler)", clothBwScene,
       make<clothBwScene>},
      {"flag-bw", "the flag as triangles (implicit Euler)", flagBwScene, make<flagBwScene>},
      {"drape-bw", "the drape as triangles (implicit Euler)", drapeBwScene, make<drapeBwScene>},
      {"bead", "a bead on a circular wire", beadScene, make<beadScene>},
      {"rod-pendulum", "a pendulum on a rigid rod", rodPendulumScene, make<rodPendulumScene>},
      {"double-pendulum", "two rigid rods: chaotic", doublePendulumScene,
       make<doublePendulumScene>},
      {"rod-chain", "four particles on rigid rods", rodChainScene, make<rodChainScene>},
      {"rope", "30 rigid rods hanging like a rope", ropeScene, make<ropeScene>},
      {"cloth-on-rods", "the cloth hung from rigid rods", clothOnRodsScene, make<clothOnRodsScene>},
  };
  return table;
}

const SceneInfo* findScene(std::string_view name) {
  for (const SceneInfo& s : scenes())
    if (s.name == name) return &s;
  return nullptr;
}

std::string sceneNames() {
  std::string out;
  for (const SceneInfo& s : scenes()) {
    if (!out.empty()) out += ", ";
    out += s.name;
  }
  return out;
}

}  // namespace a3
