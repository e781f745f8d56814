#pragma once
// Anti-aliasing by accumulation: the same frame drawn several times, each shifted by a fraction
// of a pixel, and averaged (what GL's accumulation buffer does, in memory).

#include <array>
#include <cstdint>
#include <vector>

#include "image.h"
#include "view.h"

namespace a3::render {

/// Sub-pixel offsets of a 4-sample rotated grid: no two share a row or a column, so nearly
/// horizontal and nearly vertical edges both get four levels.
inline constexpr std::array<std::array<double, 2>, 4> kJitter4 = {
    {{-0.125, -0.375}, {0.375, -0.125}, {0.125, 0.375}, {-0.375, 0.125}}};

/// The view with its picture shifted by (dx, dy) pixels (x right, y up): clip-space x gains
/// (2 dx / width) w, so every projected point moves by dx pixels whatever its depth.
View jittered(const View& view, double dx, double dy);

/// Sums pictures of one size and returns their average, rounded to the nearest level.
class Accumulator {
 public:
  void add(const Image& img);
  Image average() const;
  int count() const { return count_; }

 private:
  int width_ = 0, height_ = 0, count_ = 0;
  std::vector<std::uint32_t> sum_;
};

}  // namespace a3::render
