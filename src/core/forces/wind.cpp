#include "forces/wind.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "a3/mechanical_system.h"
#include "linalg/unit_vector.h"
#include "scene/effect_type.h"

namespace a3 {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

/// A uniform number in [0, 1) from the raw engine output: portable, unlike the standard
/// distributions, so a seed means the same breeze with every standard library.
double unit(std::mt19937& rng) { return rng() / 4294967296.0; }
}  // namespace

Wind::Wind(const WindParams& params, std::vector<Eigen::Vector3i> triangles)
    : params_(params), triangles_(std::move(triangles)) {
  params_.direction = unitVector(params_.direction);
  std::mt19937 rng(params_.seed);
  for (int k = 0; k < 3; ++k) {
    // Periods between 1.5 and 6 s: a breeze, not a flutter.
    gustFrequencies_[k] = kTwoPi / (1.5 + 4.5 * unit(rng));
    gustPhases_[k] = kTwoPi * unit(rng);
    // A direction near the mean one: the gusts turn the wind by a few tens of degrees.
    const Eigen::Vector3d r(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    gustDirections_[k] = unitVector(params_.direction + r);
  }
}

Eigen::Vector3d Wind::velocity(double t) const {
  // w(t) = speed (dir + (gust / 3) Σ_k sin(ω_k t + φ_k) e_k)
  Eigen::Vector3d w = params_.direction;
  for (int k = 0; k < 3; ++k)
    w += (params_.gust / 3.0) * std::sin(gustFrequencies_[k] * t + gustPhases_[k]) *
         gustDirections_[k];
  return params_.speed * w;
}

void Wind::addForces(ConstPoints x, ConstPoints v, double t, Points f) const {
  const Eigen::Vector3d w = velocity(t);
  const double c = params_.coefficient;
  if (triangles_.empty()) {
    // F_i = c (w - v_i)
    f.colwise() += c * w;
    f -= c * v;
    return;
  }
  for (const Eigen::Vector3i& tri : triangles_) {
    const Eigen::Vector3d a = x.col(tri[0]);
    // N = (b - a) × (c - a) = 2 A n
    const Eigen::Vector3d N = (x.col(tri[1]) - a).cross(x.col(tri[2]) - a);
    const double N2 = N.squaredNorm();
    if (N2 == 0.0) continue;  // a collapsed triangle has no normal and no area
    const Eigen::Vector3d vbar = (v.col(tri[0]) + v.col(tri[1]) + v.col(tri[2])) / 3.0;
    // u = w - v̄; with A n = N / 2 and A = |N| / 2:
    // F = A (c_n (u·n) n + c_t (u - (u·n) n)) = (c_n - c_t) (u·N) N / (2 |N|) + c_t u |N| / 2
    const Eigen::Vector3d u = w - vbar;
    const double len = std::sqrt(N2);
    const double ct = params_.friction;
    const Eigen::Vector3d F = ((c - ct) * u.dot(N) / (2.0 * len)) * N + (ct * 0.5 * len) * u;
    for (int k = 0; k < 3; ++k) f.col(tri[k]) += F / 3.0;
  }
}

double Wind::powerBound(ConstPoints x, double t) const {
  const double w2 = velocity(t).squaredNorm();
  const double c = params_.coefficient;
  if (triangles_.empty()) return static_cast<double>(x.cols()) * c * w2 / 4.0;
  const double largest = std::max(c, params_.friction);
  double area = 0.0;  // Σ A = Σ |N| / 2
  for (const Eigen::Vector3i& tri : triangles_) {
    const Eigen::Vector3d a = x.col(tri[0]);
    area += 0.5 * (x.col(tri[1]) - a).cross(x.col(tri[2]) - a).norm();
  }
  return largest * area * w2 / 4.0;
}

const EffectType& windEffectType() {
  static const EffectType type{
      "wind",
      typeid(WindParams),
      [] { return std::any(WindParams{}); },
      [](SceneFields& f, std::any& a) {
        auto& w = paramsOf<WindParams>(a);
        f.direction("direction", w.direction, "a non-zero direction");
        f.nonNegative("speed", w.speed);
        f.nonNegative("gust", w.gust);
        f.nonNegative("coefficient", w.coefficient);
        f.nonNegative("friction", w.friction);
        long long seed = w.seed;
        f.integer("seed", seed, 0, 4294967295LL);
        w.seed = static_cast<std::uint32_t>(seed);
      },
      [](MechanicalSystem& s, const std::any& a) {
        s.addEffect(std::make_unique<Wind>(paramsOf<WindParams>(a), s.surface()));
      },
  };
  return type;
}

}  // namespace a3
