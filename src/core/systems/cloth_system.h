#pragma once

#include <array>
#include <optional>
#include <vector>

#include "a3/mechanical_system.h"
#include "projections/strain_limit.h"

namespace a3 {

struct SystemType;

/// Baraff and Witkin's triangle model of the cloth (a3/triangle_stretch_shear.h,
/// a3/triangle_bend.h) in physical units, so that n changes the resolution only: the sheet's
/// stretch and shear stiffness per unit area (N/m), its bending stiffness (N m) and the
/// dampers' time constant (k_d = damping × k). A stiffness of 0 creates no term.
struct ClothTriangleParams {
  double stretch = 1000.0;
  double shear = 100.0;
  double bend = 0.002;
  double damping = 0.01;
};

/// How the cloth starts: flat in the x–z plane (it falls and swings down) or hanging in x–y.
enum class ClothPlane { kHorizontal, kVertical };

/// The same cloth at every n: the total mass and the total drag are spread evenly over the n²
/// particles, and each spring keeps its stiffness k (a square lattice of springs k resists a
/// strain ε with a force k ε per unit width, whatever its spacing, so the sheet's in-plane
/// stiffness does not change with n; its bending stiffness from the flex springs falls as the
/// spacing squared).
///
/// The defaults are the default cloth (the `cloth` scene): soft springs, so that the explicit
/// solvers keep it at the steps a person types (the trapezoidal rule up to h = 0.016, RK4 up
/// to 0.034, forward Euler up to 0.017 at n = 15), dampers along them for the fast modes, and
/// Provot's strain limit of 5%, without which such soft springs would hang like a rubber net.
struct ClothParams {
  int n = 15;          ///< an n×n grid of particles, n >= 2
  double width = 2.0;  ///< side length of the square; spacing = width / (n - 1)
  double mass = 1.0;   ///< total; each particle has mass / n²
  double kStructural = 8.0;
  double kShear = 4.0;
  double kFlex = 2.0;
  double damping = 0.005;  ///< a damper along each spring with c = damping × k (seconds)
  double drag = 4.5;       ///< total: each particle feels F = -(drag / n²) v
  double gravity = 9.8;
  /// Top-left corner of the grid (row 0, column 0).
  Eigen::Vector3d origin = Eigen::Vector3d(-1, 1, 0);
  ClothPlane plane = ClothPlane::kHorizontal;
  /// Degrees a vertical cloth leans from upright towards +z: its rows run along
  /// (0, -cos θ, sin θ) (0: hanging straight down; ignored for a horizontal cloth).
  double tilt = 0.0;
  double restLengthScale = 1.0;  ///< rest length = scale × initial length (< 1: taut)
  /// Pinned particles as (row, column); nothing given means the two corners of row 0.
  std::optional<std::vector<std::array<int, 2>>> pins;
  /// Provot's strain limiting on the structural and shear springs, when given.
  std::optional<StrainLimitParams> strainLimit = StrainLimitParams{};
  /// The triangle model, when given (beside or instead of the springs).
  std::optional<ClothTriangleParams> triangles;

  /// The first cloth of this project: springs 5 times stiffer (40, 20, 10), no dampers, no
  /// strain limit. Stable under the explicit solvers only at small steps (RK4 below 0.0135,
  /// the trapezoidal rule below 0.0025); the benchmarks and the stability suite's stiff cloth
  /// (100 times that) are built on it.
  static ClothParams classic();

  /// The pins in effect: the given ones or the two corners of row 0.
  std::vector<std::array<int, 2>> effectivePins() const;
};

/// Cloth p as Baraff and Witkin's triangles (stretch, shear, bend) instead of springs: the
/// sheet of the cloth-bw scenes.
ClothParams withTriangles(ClothParams p);

/// Cloth p as springs whose sheet is as stiff in its plane as the triangle sheet t: the same
/// cloth as t's triangles, built of springs (no triangles, no strain limit). A square lattice
/// of structural k_s, shear k_d and flex k_f springs stores (k_s + k_d + 4 k_f) eps^2 / 2 per
/// unit area under a uniaxial strain eps (each diagonal stretches by eps / 2, each flex spring
/// spans two cells) and k_d gamma^2 / 2 under a simple shear gamma, where the triangles store
/// stretch eps^2 / 2 and shear gamma^2 / 2. So k_d = shear and k_s + k_d + 4 k_f = stretch,
/// with the default cloth's k_f = k_s / 4 (450, 100 and 112.5 N/m for the default sheet), and
/// the dampers take t's damping time. The flex springs give no bending stiffness to a flat
/// sheet, so t's bend has no counterpart.
ClothParams withSpringsAsStiffAs(ClothParams p, const ClothTriangleParams& t);

/// Cloth p pinned, instead of at two corner particles, along `length` of row 0 from each corner
/// (every particle of row 0 within it): clips of a fixed physical size. A single pinned
/// particle is a point load, under which a continuous sheet's strain, and so its sag, grows
/// without bound as the grid is refined; a clip's load is spread the same at every n.
ClothParams clippedAtCorners(ClothParams p, double length);

/// An n×n mass-spring cloth: structural (2n(n-1)), shear (2(n-1)²) and flex (2n(n-2)) springs
/// whose rest lengths are their initial lengths (times restLengthScale); by default the two
/// corners of row 0 are pinned. A spring kind of stiffness 0, zero gravity, zero drag, zero
/// damping or no strain limit is not created at all.
class ClothSystem final : public MechanicalSystem {
 public:
  explicit ClothSystem(const ClothParams& p = {});

  /// Particle index of grid row i, column j.
  int indexOf(int i, int j) const { return i * params_.n + j; }
  int n() const { return params_.n; }
  /// The grid's (column, row) / (n - 1) of each particle.
  Eigen::Matrix2Xd surfaceCoordinates() const override;
  const ClothParams& params() const { return params_; }

 private:
  // The stages of the constructor, in order.
  void addGrid();
  void addPins();
  void addSprings();
  std::vector<Eigen::Vector3i> gridTriangles() const;
  void addTriangleModel(const std::vector<Eigen::Vector3i>& triangles);

  ClothParams params_;
};

/// The cloth as scene files spell it ("system": {"type": ...}).
const SystemType& clothSystemType();

}  // namespace a3
