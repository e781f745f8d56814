#pragma once
// The fields of one object of a scene file, read or written through one description: a
// system type or an effect says once how its parameters are spelt ("n", a whole number from 2
// to 1024), and the parser and the printer both follow that.

#include <Eigen/Core>
#include <any>
#include <array>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace a3 {

class SceneFields {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  /// The largest coordinate or length a scene may give: a state entry beyond 1e6 counts as a
  /// divergence, so a scene must start inside it.
  static constexpr double kSceneReach = 1e6;

  virtual ~SceneFields() = default;

  /// True while a file is read (the calls below store what it gives, and leave a field it
  /// does not give as it was); false while one is written (they print the values).
  virtual bool reading() const = 0;
  /// Whether the object has this field (always true when writing).
  virtual bool has(const char* key) const = 0;

  /// A finite number in [lo, hi] (lo itself excluded when openLo).
  virtual void number(const char* key, double& x, double lo = -kInf, double hi = kInf,
                      bool openLo = false) = 0;
  void positive(const char* key, double& x) { number(key, x, 0.0, kInf, true); }
  void nonNegative(const char* key, double& x) { number(key, x, 0.0); }
  /// A mass in kg from 1e-100 to 1e100: a particle's share of it (a cloth's over up to
  /// 1024 x 1024 particles), its inverse and its weight stay normal doubles.
  void mass(const char* key, double& x) { number(key, x, 1e-100, 1e100); }
  /// A whole number in [lo, hi].
  virtual void integer(const char* key, long long& x, long long lo, long long hi) = 0;
  void integer(const char* key, int& x, int lo, int hi) {
    long long v = x;
    integer(key, v, lo, hi);
    x = static_cast<int>(v);
  }
  /// [x, y, z], finite numbers.
  virtual void vec3(const char* key, Eigen::Vector3d& x) = 0;
  /// A point a scene may hold: [x, y, z] with each coordinate within ±kSceneReach.
  void point(const char* key, Eigen::Vector3d& x) {
    vec3(key, x);
    if (reading() && !(x.cwiseAbs().maxCoeff() <= kSceneReach))
      fail(key, "a point within 1e6 of the origin in each coordinate");
  }
  /// A length a scene may hold: in (0, kSceneReach].
  void length(const char* key, double& x) { number(key, x, 0.0, kSceneReach, true); }
  /// [x, y, z], finite and not all zero, at any scale: a direction or a normal (`expected` says
  /// which in the message).
  void direction(const char* key, Eigen::Vector3d& x, const char* expected) {
    vec3(key, x);
    if (reading() && !(x.cwiseAbs().maxCoeff() > 0.0)) fail(key, expected);
  }
  virtual void boolean(const char* key, bool& x) = 0;
  /// One of `words`, by its index.
  virtual void word(const char* key, int& index, const std::vector<std::string_view>& words) = 0;
  /// An array of pairs [a, b] of whole numbers, each in [0, bound); `pair` names the pair in
  /// messages ("[row, column]") and `inside` what the bound is ("inside the 4 x 4 cloth").
  virtual void pairs(const char* key, std::vector<std::array<int, 2>>& x, int bound,
                     const char* pair, const std::string& inside) = 0;

  /// An enumeration spelt as words: choice("plane", p.plane, {{"horizontal", kHorizontal}, …}).
  template <class E>
  void choice(const char* key, E& x,
              std::initializer_list<std::pair<std::string_view, E>> options) {
    std::vector<std::string_view> words;
    int index = 0;
    for (const auto& o : options) {
      if (o.second == x) index = static_cast<int>(words.size());
      words.push_back(o.first);
    }
    word(key, index, words);
    x = (options.begin() + index)->second;
  }

  /// Refuses the value a file gives for `key`: "PATH.key: found V, expected `expected`".
  [[noreturn]] virtual void fail(const char* key, const std::string& expected) const = 0;
};

/// A type's parameters P inside the std::any its functions receive.
template <class P>
P& paramsOf(std::any& a) {
  return std::any_cast<P&>(a);
}
template <class P>
const P& paramsOf(const std::any& a) {
  return std::any_cast<const P&>(a);
}

}  // namespace a3
