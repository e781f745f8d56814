#pragma once
// A uniform grid of cubic cells, hashed into a fixed table: the broad phase of self-collision.
// Boxes are stored in every cell they overlap; a query visits each stored box that overlaps
// its own box exactly once. The tables are sized at construction: no allocation per build.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace a3 {

class SpatialHash {
 public:
  using Box = Eigen::AlignedBox3d;
  using Cell = std::array<std::int32_t, 3>;
  /// The most cells a box spans along an axis (its extent at most kSpan - 1 cells), and in all.
  static constexpr int kSpan = 3, kCells = kSpan * kSpan * kSpan;

  /// Room for `capacity` boxes, each in up to kCells cells.
  explicit SpatialHash(int capacity);

  /// Stores boxes[0 .. count) in cells of side `cell`, which must be at least the largest extent
  /// of any box stored or queried over kSpan - 1 (so that each spans at most kSpan cells along
  /// each axis). The
  /// boxes are not copied: they must stay as they are until the next build.
  void build(const Box* boxes, int count, double cell);

  /// Calls visit(k) once for each stored box k that overlaps `box`. A pair of boxes shares
  /// one or more cells; it is reported from the first of them, the cell whose coordinates are the
  /// larger of the two boxes' lowest cells on each axis, so that no pair comes twice. Returns
  /// the entries it looked at (its cost).
  template <class Visit>
  long query(const Box& box, Visit&& visit) const {
    return query(box, 0, visit);
  }
  /// The same for the stored boxes k >= first only (each pair of one set once: first = own + 1).
  template <class Visit>
  long query(const Box& box, int first, Visit&& visit) const {
    const Cell lo = cellOf(box.min()), hi = cellOf(box.max());
    long scanned = 0;
    Cell c;
    for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0])
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
        for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2]) {
          const std::uint32_t b = bucketOf(c);
          // Entries ascend in k within a bucket: from the last down to the first k >= first.
          for (int e = start_[b + 1] - 1; e >= start_[b]; --e) {
            const Entry& entry = entries_[e];
            if (entry.k < first) break;
            ++scanned;
            // Reported from another cell (or a different cell in this bucket)? One test for
            // the three axes (no early exit: the outcome is hard to predict).
            const bool here = (int(c[0] == std::max(lo[0], entry.low[0])) &
                               int(c[1] == std::max(lo[1], entry.low[1])) &
                               int(c[2] == std::max(lo[2], entry.low[2]))) != 0;
            if (here && overlap(boxes_[entry.k], box)) visit(entry.k);
          }
        }
    return scanned;
  }

  double cell() const { return cell_; }

 private:
  /// Whether closed boxes a and b overlap: a_min <= b_max and b_min <= a_max on every axis.
  static bool overlap(const Box& a, const Box& b) {
    return (int(a.min()[0] <= b.max()[0]) & int(b.min()[0] <= a.max()[0]) &
            int(a.min()[1] <= b.max()[1]) & int(b.min()[1] <= a.max()[1]) &
            int(a.min()[2] <= b.max()[2]) & int(b.min()[2] <= a.max()[2])) != 0;
  }
  /// floor(p / cell) on each axis, clamped far beyond any scene (NaN to 0) so that the integer
  /// conversion is defined; the clamp is monotone, so boxes that overlap still share a cell.
  /// (The floor by truncation and a correction: std::floor is a library call on baseline x86-64.)
  Cell cellOf(const Eigen::Vector3d& p) const {
    Cell c;
    for (int a = 0; a < 3; ++a) {
      const double q = p[a] * inverse_;
      if (q > -1e9 && q < 1e9) {
        const auto t = static_cast<std::int32_t>(q);  // toward zero
        c[a] = t - (static_cast<double>(t) > q);
      } else {
        c[a] = q > 0 ? 1000000000 : 0;
      }
    }
    return c;
  }
  /// Teschner et al.'s (2003) hash of a cell: (x p1 xor y p2 xor z p3) mod buckets.
  std::uint32_t bucketOf(const Cell& c) const {
    const std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 73856093u ^
                            static_cast<std::uint64_t>(c[1]) * 19349663u ^
                            static_cast<std::uint64_t>(c[2]) * 83492791u;
    return static_cast<std::uint32_t>(h ^ (h >> 32)) & mask_;
  }

  /// A stored box in one of its buckets, with its lowest cell (read first by a query).
  struct Entry {
    int k;
    Cell low;
  };

  double cell_ = 1.0, inverse_ = 1.0;  ///< the cell's side and its inverse
  std::uint32_t mask_ = 0;             ///< buckets - 1 (a power of two)
  std::vector<int> start_;             ///< bucket b holds entries_[start_[b] .. start_[b + 1])
  std::vector<Entry> entries_;         ///< grouped by bucket, ascending in k within each
  std::vector<int> fill_;              ///< the next free entry of each bucket while building
  std::vector<std::uint32_t>
      buckets_;  ///< the distinct buckets of box k: [kCells k, kCells k + count_[k])
  std::vector<std::uint8_t> count_;
  std::vector<Cell> low_;       ///< each stored box's lowest cell
  const Box* boxes_ = nullptr;  ///< the stored boxes (the caller's)
};

}  // namespace a3
