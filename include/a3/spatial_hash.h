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
  using Cell = std::array<std::int64_t, 3>;

  /// Room for `capacity` boxes, each in up to 8 cells (a cell at least as large as any box).
  explicit SpatialHash(int capacity);

  /// Stores boxes[0 .. count) in cells of side `cell`, which must be at least the largest extent
  /// of any box stored or queried (so that each spans at most 2 cells along each axis).
  void build(const Box* boxes, int count, double cell);

  /// Calls visit(k) once for each stored box k that overlaps `box`. A pair of boxes shares
  /// one or more cells; it is reported from the first of them, the cell whose coordinates are the
  /// larger of the two boxes' lowest cells on each axis, so that no pair comes twice.
  template <class Visit>
  void query(const Box& box, Visit&& visit) const {
    query(box, 0, visit);
  }
  /// The same for the stored boxes k >= first only (each pair of one set once: first = own + 1).
  template <class Visit>
  void query(const Box& box, int first, Visit&& visit) const {
    const Cell lo = cellOf(box.min()), hi = cellOf(box.max());
    Cell c;
    for (c[0] = lo[0]; c[0] <= hi[0]; ++c[0])
      for (c[1] = lo[1]; c[1] <= hi[1]; ++c[1])
        for (c[2] = lo[2]; c[2] <= hi[2]; ++c[2]) {
          const std::uint32_t b = bucketOf(c);
          for (int e = start_[b]; e < start_[b + 1]; ++e) {
            const int k = entries_[e];
            if (k < first) continue;
            const Cell& klo = low_[k];
            if (c[0] != std::max(lo[0], klo[0]) || c[1] != std::max(lo[1], klo[1]) ||
                c[2] != std::max(lo[2], klo[2]))
              continue;  // reported from another cell (or a different cell in this bucket)
            if (boxes_[k].intersects(box)) visit(k);
          }
        }
  }

  double cell() const { return cell_; }

 private:
  Cell cellOf(const Eigen::Vector3d& p) const;
  std::uint32_t bucketOf(const Cell& c) const;

  double cell_ = 1.0;
  std::uint32_t mask_ = 0;    ///< buckets - 1 (a power of two)
  std::vector<int> start_;    ///< bucket b holds entries_[start_[b] .. start_[b + 1])
  std::vector<int> entries_;  ///< box indices, grouped by bucket
  std::vector<int> fill_;     ///< the next free entry of each bucket while building
  std::vector<Cell> low_;     ///< each stored box's lowest cell
  std::vector<Box> boxes_;    ///< the stored boxes
};

}  // namespace a3
