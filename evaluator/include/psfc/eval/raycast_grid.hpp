// A uniform grid over a field's segments for nearest-hit ray casts (SPEC §2 sonar). Built once
// per field; every query is const, allocation-free and thread-safe.
//
// Exactness: a cast returns exactly what ray_cast_brute_force returns (same t bits, same
// segment index), because
// - insertion is a supercover: a segment goes into every cell whose closed box it touches,
//   corners included. The boxes are widened by margin_m() (1e-9 of the field's extent) so that
//   floating-point rounding in the intersection (~1e-15 m) can never report a hit outside the
//   cells that hold the segment: a superset of the exact supercover, never a subset;
// - the traversal (Amanatides–Woo DDA) stops only when the best hit so far is nearer than the
//   entry of the next cell by more than margin_m(), so no segment of a later cell can be nearer
//   or tie;
// - each candidate is tested with the same ray_segment_t and the same min (ties to the lowest
//   segment index) as the brute force.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "psfc/eval/geometry.hpp"

namespace psfc::eval {

/// How the grid is laid out.
struct GridOptions {
  /// Side of a square cell [m]; 0 picks it from the segment count and field extent
  /// (see RaycastGrid::automatic_cell_size_m).
  double cell_size_m = 0.0;
};

class RaycastGrid {
 public:
  /// One segment as stored in a cell: its endpoints inline, so a cell's candidates are one
  /// contiguous run of memory.
  struct Entry {
    Segment wall;         ///< the segment's endpoints [m]
    std::uint32_t index;  ///< index into the segment list the grid was built from
  };

  RaycastGrid() = default;
  /// Builds the grid; its bounds enclose every segment (walls on the field border included).
  /// Throws std::invalid_argument for a non-finite coordinate or a negative cell size.
  explicit RaycastGrid(std::span<const Segment> segments, GridOptions options = {});

  /// Nearest hit of the ray origin + t·dir with 0 ≤ t ≤ max_range_m (dir a unit vector, t in
  /// metres); equals ray_cast_brute_force over the same segments to the last bit.
  [[nodiscard]] RayHit cast(Vec2 origin, Vec2 dir, double max_range_m) const noexcept {
    return cast(origin, dir, max_range_m, 0.0, kNoHit);
  }
  /// The rest of a cast whose caller has already tested every segment hit nearer than
  /// from_t_m and knows a hit at known_best_m: the traversal starts where the ray reaches
  /// from_t_m and stops once no later cell can hold a hit at or below known_best_m. The result
  /// is a brute-force hit (or none) that is at most, in (t, index) order, every brute-force hit
  /// with from_t_m ≤ t ≤ known_best_m; so the lesser of it and the caller's best is exact.
  [[nodiscard]] RayHit cast(Vec2 origin, Vec2 dir, double max_range_m, double from_t_m,
                            double known_best_m) const noexcept;

  /// Cell side chosen when GridOptions::cell_size_m is 0 [m]: 0.7·sqrt(area / segments),
  /// clamped to [0.25, 1] m (1 m for a 50-segment 10x10 m office, 0.35 m at 400 segments).
  [[nodiscard]] static double automatic_cell_size_m(std::size_t segment_count, double width_m,
                                                    double height_m) noexcept;

  [[nodiscard]] int columns() const noexcept { return columns_; }
  [[nodiscard]] int rows() const noexcept { return rows_; }
  [[nodiscard]] double cell_size_m() const noexcept { return cell_size_m_; }
  /// Lower-left corner of cell (0, 0) [m].
  [[nodiscard]] Vec2 origin() const noexcept { return {x0_m_, y0_m_}; }
  /// Widening of every cell box at insertion, and slack of the early exit [m].
  [[nodiscard]] double margin_m() const noexcept { return margin_m_; }
  [[nodiscard]] std::size_t segment_count() const noexcept { return segment_count_; }
  /// Column / row holding coordinate x / y [m], clamped to the grid.
  [[nodiscard]] int column_of(double x_m) const noexcept;
  [[nodiscard]] int row_of(double y_m) const noexcept;
  /// The segments inserted into cell (column, row).
  [[nodiscard]] std::span<const Entry> cell(int column, int row) const noexcept {
    const auto c = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                   static_cast<std::size_t>(column);
    return {entries_.data() + cell_begin_[c], entries_.data() + cell_begin_[c + 1]};
  }
  /// Total entries over all cells (a segment counts once per cell it is in).
  [[nodiscard]] std::size_t entry_count() const noexcept { return entries_.size(); }
  /// Heap memory held [bytes].
  [[nodiscard]] std::size_t memory_bytes() const noexcept {
    return cell_begin_.capacity() * sizeof(std::uint32_t) + entries_.capacity() * sizeof(Entry);
  }

 private:
  double x0_m_ = 0.0;           // lower-left corner of the grid [m]
  double y0_m_ = 0.0;
  double cell_size_m_ = 1.0;    // cell side [m]
  double inv_cell_size_ = 1.0;  // 1 / cell side [1/m]
  double margin_m_ = 0.0;       // see margin_m()
  int columns_ = 0;
  int rows_ = 0;
  std::size_t segment_count_ = 0;
  std::vector<std::uint32_t> cell_begin_;  // CSR offsets: cell c holds entries [begin[c], begin[c+1])
  std::vector<Entry> entries_;             // all cells' entries, row-major by cell
};

}  // namespace psfc::eval
