#include "a3/spatial_hash.h"

#include <algorithm>
#include <cmath>

namespace a3 {

SpatialHash::SpatialHash(int capacity) {
  // Twice as many buckets as boxes (a power of two): few boxes of other cells share a bucket.
  std::uint32_t buckets = 16;
  while (buckets < 2u * static_cast<std::uint32_t>(std::max(capacity, 1))) buckets *= 2;
  mask_ = buckets - 1;
  start_.assign(buckets + 1, 0);
  fill_.assign(buckets, 0);
  entries_.resize(8 * static_cast<std::size_t>(std::max(capacity, 1)));
  low_.resize(std::max(capacity, 1));
  boxes_.resize(std::max(capacity, 1));
}

SpatialHash::Cell SpatialHash::cellOf(const Eigen::Vector3d& p) const {
  // floor(p / cell) on each axis, clamped far beyond any scene (NaN to 0) so that the integer
  // conversion is defined.
  Cell c;
  for (int a = 0; a < 3; ++a) {
    const double q = std::floor(p[a] / cell_);
    c[a] = q > -1e15 && q < 1e15 ? static_cast<std::int64_t>(q) : (q > 0 ? 1000000000000000 : 0);
  }
  return c;
}

std::uint32_t SpatialHash::bucketOf(const Cell& c) const {
  // Teschner et al.'s (2003) hash of a cell: (x p1 xor y p2 xor z p3) mod buckets.
  const std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 73856093u ^
                          static_cast<std::uint64_t>(c[1]) * 19349663u ^
                          static_cast<std::uint64_t>(c[2]) * 83492791u;
  return static_cast<std::uint32_t>(h ^ (h >> 32)) & mask_;
}

void SpatialHash::build(const Box* boxes, int count, double cell) {
  cell_ = cell > 0 && std::isfinite(cell) ? cell : 1.0;
  const std::uint32_t buckets = mask_ + 1;
  if (count > static_cast<int>(boxes_.size())) {  // beyond the capacity (not in a step)
    boxes_.resize(count);
    low_.resize(count);
    entries_.resize(8 * static_cast<std::size_t>(count));
  }
  std::fill(start_.begin(), start_.end(), 0);
  // The distinct buckets of box k's cells (at most 8), each counted once per box.
  auto bucketsOf = [&](int k, std::uint32_t(&out)[8]) {
    const Cell lo = cellOf(boxes[k].min()), hi = cellOf(boxes[k].max());
    int m = 0;
    Cell c;
    for (c[0] = lo[0]; c[0] <= std::min(hi[0], lo[0] + 1); ++c[0])
      for (c[1] = lo[1]; c[1] <= std::min(hi[1], lo[1] + 1); ++c[1])
        for (c[2] = lo[2]; c[2] <= std::min(hi[2], lo[2] + 1); ++c[2]) {
          const std::uint32_t b = bucketOf(c);
          if (std::find(out, out + m, b) == out + m) out[m++] = b;
        }
    return m;
  };
  std::uint32_t own[8];
  for (int k = 0; k < count; ++k) {
    boxes_[k] = boxes[k];
    low_[k] = cellOf(boxes[k].min());
    const int m = bucketsOf(k, own);
    for (int q = 0; q < m; ++q) ++start_[own[q] + 1];
  }
  // Prefix sums: start_[b] = the entries of the buckets before b.
  for (std::uint32_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  std::copy(start_.begin(), start_.end() - 1, fill_.begin());
  for (int k = 0; k < count; ++k) {
    const int m = bucketsOf(k, own);
    for (int q = 0; q < m; ++q) entries_[fill_[own[q]]++] = k;
  }
}

}  // namespace a3
