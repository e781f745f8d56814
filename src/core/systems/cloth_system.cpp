#include "systems/cloth_system.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "a3/system_type.h"
#include "forces/gravity.h"
#include "forces/springs.h"
#include "forces/triangle_bend.h"
#include "forces/triangle_stretch_shear.h"
#include "forces/viscous_drag.h"
#include "systems/lattice_springs_effect.h"

namespace a3 {

ClothParams ClothParams::classic() {
  ClothParams p;
  p.kStructural = 40.0;
  p.kShear = 20.0;
  p.kFlex = 10.0;
  p.damping = 0.0;
  p.strainLimit.reset();
  return p;
}

ClothParams withTriangles(ClothParams p) {
  p.kStructural = p.kShear = p.kFlex = p.damping = 0;
  p.strainLimit.reset();
  p.triangles = ClothTriangleParams{};
  return p;
}

ClothParams withSpringsAsStiffAs(ClothParams p, const ClothTriangleParams& t) {
  p.triangles.reset();
  p.strainLimit.reset();
  p.kShear = t.shear;
  p.kStructural = (t.stretch - t.shear) / 2;  // k_s + k_d + 4 (k_s / 4) = stretch
  p.kFlex = p.kStructural / 4;
  p.damping = t.damping;
  return p;
}

ClothParams clippedAtCorners(ClothParams p, double length) {
  const double spacing = p.width / (p.n - 1);
  std::vector<std::array<int, 2>> pins;
  for (int j = 0; j < p.n; ++j)
    if (j * spacing <= length + 1e-9 || (p.n - 1 - j) * spacing <= length + 1e-9)
      pins.push_back({0, j});
  p.pins = pins;
  return p;
}

std::vector<std::array<int, 2>> ClothParams::effectivePins() const {
  if (pins) return *pins;
  return {{0, 0}, {0, n - 1}};
}

ClothSystem::ClothSystem(const ClothParams& p) : MechanicalSystem("cloth"), params_(p) {
  if (p.n < 2) throw std::invalid_argument("a cloth needs n >= 2");
  addGrid();
  addPins();
  if (p.gravity != 0)
    addEffect(std::make_unique<Gravity>(masses(), Eigen::Vector3d(0, -p.gravity, 0)));
  if (p.drag > 0) addEffect(std::make_unique<ViscousDrag>(p.drag / (double(p.n) * p.n)));
  addSprings();
  std::vector<Eigen::Vector3i> triangles = gridTriangles();
  if (p.triangles) addTriangleModel(triangles);
  setSurface(std::move(triangles));
  finalize();
}

// The n × n particles, mass / n² each, at origin + j spacing x̂ + i rowStep.
void ClothSystem::addGrid() {
  const ClothParams& p = params_;
  const int n = p.n;
  const double spacing = p.width / (n - 1);
  const double particles = double(n) * n;
  // Column j runs along +x; row i along +z (horizontal: the cloth starts flat at height
  // origin.y)
  // or along (0, -cos θ, sin θ) (vertical: it starts hanging, leaning by the tilt θ).
  const double tilt = p.tilt * EIGEN_PI / 180.0;
  const Eigen::Vector3d rowStep =
      p.plane == ClothPlane::kHorizontal
          ? Eigen::Vector3d(0, 0, spacing)
          : Eigen::Vector3d(0, -spacing * std::cos(tilt), spacing * std::sin(tilt));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      addParticle(p.origin + Eigen::Vector3d(j * spacing, 0, 0) + i * rowStep, p.mass / particles);
}

// The effective pins (ClothParams::effectivePins); throws for one outside the grid.
void ClothSystem::addPins() {
  const int n = params_.n;
  for (const auto& rc : params_.effectivePins()) {
    if (rc[0] < 0 || rc[0] >= n || rc[1] < 0 || rc[1] >= n)
      throw std::invalid_argument("cloth pin outside the grid");
    pin(indexOf(rc[0], rc[1]));
  }
}

// The structural, shear and flex springs of every kind whose stiffness is not 0, and the
// strain limit on them when given.
void ClothSystem::addSprings() {
  const ClothParams& p = params_;
  const int n = p.n;
  const double spacing = p.width / (n - 1);
  auto springs = std::make_unique<Springs>();
  // Rest length r = s · spacing · |(Δi, Δj)|, from the grid rather than from the particles'
  // rounded positions: every spring of a kind gets the same r to the bit, so the springs'
  // runs are uniform (springs.h) and the kernel reads no per-spring rest length.
  auto link = [&](int i0, int j0, int i1, int j1, double k, SpringKind kind) {
    if (i1 >= n || j1 < 0 || j1 >= n || k == 0) return;
    const int di = i1 - i0, dj = j1 - j0;
    const double rest = p.restLengthScale * spacing * std::sqrt(double(di * di + dj * dj));
    springs->add(indexOf(i0, j0), indexOf(i1, j1), rest, k, kind, p.damping * k);
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      link(i, j, i, j + 1, p.kStructural, SpringKind::kStructural);
      link(i, j, i + 1, j, p.kStructural, SpringKind::kStructural);
      link(i, j, i + 1, j + 1, p.kShear, SpringKind::kShear);
      link(i, j, i + 1, j - 1, p.kShear, SpringKind::kShear);
      link(i, j, i, j + 2, p.kFlex, SpringKind::kFlex);
      link(i, j, i + 2, j, p.kFlex, SpringKind::kFlex);
    }
  }
  if (springs->size() > 0) {
    const Springs& added = addEffect(std::move(springs));
    if (p.strainLimit)
      addProjection(std::make_unique<StrainLimit>(added, inverseMasses(), *p.strainLimit));
  }
}

// Two triangles per cell, split along the (i, j)–(i+1, j+1) diagonal.
std::vector<Eigen::Vector3i> ClothSystem::gridTriangles() const {
  const int n = params_.n;
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(2 * (n - 1) * (n - 1));
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      triangles.emplace_back(indexOf(i, j), indexOf(i + 1, j + 1), indexOf(i, j + 1));
      triangles.emplace_back(indexOf(i, j), indexOf(i + 1, j), indexOf(i + 1, j + 1));
    }
  }
  return triangles;
}

// Baraff and Witkin's stretch and shear, and bend, terms on the triangles (those of stiffness
// not 0); throws for a parameter that is negative or not finite.
void ClothSystem::addTriangleModel(const std::vector<Eigen::Vector3i>& triangles) {
  const int n = params_.n;
  const double spacing = params_.width / (n - 1);
  const ClothTriangleParams& t = *params_.triangles;
  for (const auto& [field, value] : {std::pair<const char*, double>{"stretch", t.stretch},
                                     {"shear", t.shear},
                                     {"bend", t.bend},
                                     {"damping", t.damping}})
    if (!(value >= 0.0) || !std::isfinite(value))
      throw std::invalid_argument(std::string("cloth triangles: ") + field + ": found " +
                                  std::to_string(value) + ", expected a finite number >= 0");
  // The rest (u, v) of particle (i, j) is (j, i) × spacing: the grid as it was woven (not
  // scaled by restLengthScale, which belongs to the springs).
  Eigen::Matrix2Xd uv = Eigen::Matrix2Xd::Zero(2, particleCount());
  Eigen::Matrix3Xd rest(3, n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      uv.col(indexOf(i, j)) = Eigen::Vector2d(j * spacing, i * spacing);
      rest.col(indexOf(i, j)) = initialPosition(indexOf(i, j));
    }
  if (t.stretch != 0 || t.shear != 0)
    addEffect(std::make_unique<TriangleStretchShear>(triangles, uv, t.stretch, t.shear, t.damping));
  if (t.bend != 0) addEffect(std::make_unique<TriangleBend>(triangles, rest, t.bend, t.damping));
}

namespace {
// The cloth's fields of a scene file's "system".
void clothFields(SceneFields& f, std::any& a) {
  auto& p = paramsOf<ClothParams>(a);
  f.integer("n", p.n, 2, 1024);
  f.length("width", p.width);
  f.mass("mass", p.mass);
  f.point("origin", p.origin);
  f.choice("plane", p.plane,
           {{"horizontal", ClothPlane::kHorizontal}, {"vertical", ClothPlane::kVertical}});
  // Written only when set, so that the scene files of upright cloths do not change.
  if (f.reading() || p.tilt != 0) f.number("tilt", p.tilt, -90, 90);
  std::vector<std::array<int, 2>> pins = p.effectivePins();
  const std::string grid = std::to_string(p.n) + " x " + std::to_string(p.n);
  f.pairs("pins", pins, p.n, "[row, column]",
          "a grid position inside the " + grid + " cloth (0.." + std::to_string(p.n - 1) + ")");
  if (f.reading() && f.has("pins")) p.pins = pins;
}

// The cloth's own effects: gravity, drag, the lattice springs, the strain limit, the triangles.
std::vector<SystemEffect> clothEffects(std::any& a) {
  auto& p = paramsOf<ClothParams>(a);
  return std::vector<SystemEffect>{
      gravityEffect(p.gravity),
      dragEffect(p.drag, ClothParams{}.drag),
      latticeSpringsEffect(p),
      {"strainLimit", p.strainLimit.has_value(), [&p] { p.strainLimit.reset(); },
       [&p](SceneFields& f) {
         if (f.reading()) p.strainLimit = StrainLimitParams{};
         f.positive("max", p.strainLimit->max);
         f.integer("iterations", p.strainLimit->iterations, 1, 1000);
         f.boolean("shear", p.strainLimit->shear);
         // Written only when set, so that the scene files of sweeps alone do not change.
         if (f.reading() || p.strainLimit->exact) f.boolean("exact", p.strainLimit->exact);
         if (f.reading() || !p.strainLimit->tethers) f.boolean("tethers", p.strainLimit->tethers);
         if (f.reading() || p.strainLimit->chebyshev != StrainLimitParams{}.chebyshev)
           f.number("chebyshev", p.strainLimit->chebyshev, 0.0, StrainLimitParams::kMaxChebyshev);
       }},
      {"triangles", p.triangles.has_value(), [&p] { p.triangles.reset(); },
       [&p](SceneFields& f) {
         if (f.reading()) p.triangles = ClothTriangleParams{};
         f.nonNegative("stretch", p.triangles->stretch);
         f.nonNegative("shear", p.triangles->shear);
         f.nonNegative("bend", p.triangles->bend);
         f.nonNegative("damping", p.triangles->damping);
       }}};
}
}  // namespace

const SystemType& clothSystemType() {
  static const SystemType type{
      "cloth",
      "an n x n mass-spring cloth",
      typeid(ClothParams),
      [] { return std::any(ClothParams{}); },
      clothFields,
      clothEffects,
      [](const std::any& a) -> std::unique_ptr<ParticleSystem> {
        return std::make_unique<ClothSystem>(paramsOf<ClothParams>(a));
      },
      [](const std::any& a) {
        const auto& p = paramsOf<ClothParams>(a);
        return long(p.n) * p.n;
      },
      true,
      false,
  };
  return type;
}

Eigen::Matrix2Xd ClothSystem::surfaceCoordinates() const {
  const int n = params_.n;
  if (n < 2) return Eigen::Matrix2Xd(2, 0);
  Eigen::Matrix2Xd uv = Eigen::Matrix2Xd::Zero(2, particleCount());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) uv.col(indexOf(i, j)) << double(j) / (n - 1), double(i) / (n - 1);
  return uv;
}

}  // namespace a3
