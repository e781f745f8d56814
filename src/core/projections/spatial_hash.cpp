#include "projections/spatial_hash.h"

#include <algorithm>
#include <cmath>

namespace a3 {

SpatialHash::SpatialHash(int capacity) {
  // Eight times as many buckets as boxes (a power of two), as many as the entries or more: few
  // boxes of other cells share a bucket (2 times made the folded heap's passes 1.5 times dearer).
  std::uint32_t buckets = 16;
  while (buckets < 8u * static_cast<std::uint32_t>(std::max(capacity, 1))) buckets *= 2;
  mask_ = buckets - 1;
  start_.assign(buckets + 1, 0);
  fill_.assign(buckets, 0);
  const std::size_t n = std::max(capacity, 1);
  entries_.resize(kCells * n);
  buckets_.resize(kCells * n);
  count_.resize(n);
  low_.resize(n);
}

void SpatialHash::build(const Box* boxes, int count, double cell) {
  cell_ = cell > 0 && std::isfinite(cell) ? cell : 1.0;
  inverse_ = 1.0 / cell_;
  boxes_ = boxes;
  const std::uint32_t buckets = mask_ + 1;
  if (count > static_cast<int>(low_.size())) {  // beyond the capacity (not in a step)
    low_.resize(count);
    count_.resize(count);
    buckets_.resize(kCells * static_cast<std::size_t>(count));
    entries_.resize(kCells * static_cast<std::size_t>(count));
  }
  std::fill(start_.begin(), start_.end(), 0);
  // The distinct buckets of each box's cells (at most kCells), each counted once per box.
  for (int k = 0; k < count; ++k) {
    const Cell lo = cellOf(boxes[k].min()), hi = cellOf(boxes[k].max());
    low_[k] = lo;
    std::uint32_t* own = &buckets_[kCells * static_cast<std::size_t>(k)];
    int m = 0;
    Cell c;
    for (c[0] = lo[0]; c[0] <= std::min(hi[0], lo[0] + kSpan - 1); ++c[0])
      for (c[1] = lo[1]; c[1] <= std::min(hi[1], lo[1] + kSpan - 1); ++c[1])
        for (c[2] = lo[2]; c[2] <= std::min(hi[2], lo[2] + kSpan - 1); ++c[2]) {
          const std::uint32_t b = bucketOf(c);
          if (std::find(own, own + m, b) == own + m) {
            own[m++] = b;
            ++start_[b + 1];
          }
        }
    count_[k] = static_cast<std::uint8_t>(m);
  }
  // Prefix sums: start_[b] = the entries of the buckets before b.
  for (std::uint32_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  std::copy(start_.begin(), start_.end() - 1, fill_.begin());
  for (int k = 0; k < count; ++k) {
    const std::uint32_t* own = &buckets_[kCells * static_cast<std::size_t>(k)];
    for (int q = 0; q < count_[k]; ++q) entries_[fill_[own[q]]++] = Entry{k, low_[k]};
  }
}

}  // namespace a3
