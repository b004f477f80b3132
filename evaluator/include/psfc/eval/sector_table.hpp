// A precomputed "where could this ray hit first" table for rays of bounded range, the fast path
// of the sonar sweep (SPEC §2: 33 rays of at most 5 m per step).
//
// For every origin cell (a square of cell_size_m) and every direction sector (sector_count
// equal sectors of the full turn), the table lists the segments that some ray starting in the
// cell, pointing into the sector, could hit first within range_m, sorted by a lower bound on the
// hit distance, the first list_length of them kept. A cast walks its list, stops as soon as the
// next bound exceeds the best hit so far, and falls back to the grid's DDA when the list was
// truncated before that happened; the DDA then starts at the first bound left out, since every
// nearer candidate was in the list. It therefore returns exactly ray_cast_brute_force's answer
// (same t bits, same segment).
//
// Why it is exact: the candidates are every segment meeting a convex superset of the rays'
// reach (the cell ⊕ the sector's triangle of radius range_m / cos(half sector)), widened by a
// margin far above the rounding of ray_segment_t; each bound is the distance from the cell to
// the part of the segment inside that region, minus the margin, so no ray of the family can
// hit the segment nearer than the bound. A candidate is left out only when a *blocker* proves it
// can never be first: a segment that every ray of the family hits (checked at the four cell
// corners and the two sector edges, on the segment shortened by a margin, which suffices
// because for one direction the origins whose ray hits a segment form a convex set, and from
// one point the directions that hit it form an arc), no farther than U; a candidate whose
// bound exceeds U + margin is always behind it.
//
// Memory is proportional to the area within range of some segment, not to the field's area:
// a cell that no segment comes within range of shares one block of empty lists (such a ray
// hits nothing), and the cell side grows until the table fits memory_budget_bytes. A list entry
// is 4 bytes (a 16-bit index and a 16-bit bound rounded down to 2^-13 m for the 5 m sonar), so
// a table serves at most kMaxSegments segments.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "psfc/eval/geometry.hpp"
#include "psfc/eval/raycast_grid.hpp"

namespace psfc::eval {

/// Layout of the sector table.
struct SectorTableOptions {
  bool enabled = true;       ///< false: no table, every cast goes through the grid's DDA
  double range_m = 5.0;      ///< longest ray the table answers [m]; the sonar's sonar_max_m (SPEC §2)
  /// Side of an origin cell [m]; 0 = automatic: the smallest side from 0.25 m up (×1.1 steps)
  /// whose table fits the memory budget.
  double cell_size_m = 0.0;
  int sector_count = 48;     ///< direction sectors over the full turn (48: 7.5°, the beam's ray spacing)
  int list_length = 4;       ///< candidates kept per (cell, sector), at least 2; more fall back to the DDA
  /// Memory the automatic cell side keeps the table within [bytes]: the largest of this,
  /// budget_bytes_per_m2 for every square metre within range of a segment (estimated as the sum
  /// over segments of their bounding box grown by range_m, capped at the field's area), and
  /// budget_bytes_per_segment per segment. 768 KiB keeps a 10 × 10 m office of up to ~190
  /// segments at 0.37 m cells, under 1 MB with its grid; denser fields get smaller cells.
  std::size_t memory_budget_bytes = 768 * 1024;
  std::size_t budget_bytes_per_m2 = 2048;      ///< see memory_budget_bytes: 20 MB for a 100 × 100 m building
  std::size_t budget_bytes_per_segment = 4096; ///< see memory_budget_bytes: 1.6 MB for 400 segments
  /// A cell with more segments than this within range is not tabulated: its casts go through
  /// the DDA. Bounds the build time of fields with dense clusters of tiny segments.
  int max_segments_per_cell = 4096;
};

class SectorTable {
 public:
  /// Most segments a table indexes (16-bit indices, two values kept as sentinels).
  static constexpr std::size_t kMaxSegments = 65534;

  SectorTable() = default;
  /// Builds the table over the grid's bounds for the same segments the grid was built from.
  /// Throws std::invalid_argument for a non-positive range, cell size, sector or list count,
  /// and for more than kMaxSegments segments.
  SectorTable(std::span<const Segment> segments, const RaycastGrid& grid, SectorTableOptions options = {});

  [[nodiscard]] bool empty() const noexcept { return lists_.empty(); }
  [[nodiscard]] const SectorTableOptions& options() const noexcept { return options_; }
  /// The origin cells' side actually used [m] (the automatic choice when options().cell_size_m is 0).
  [[nodiscard]] double cell_size_m() const noexcept { return cell_size_m_; }

  /// Sector holding direction angle_rad (any real angle) [rad].
  [[nodiscard]] int sector_of(double angle_rad) const noexcept {
    const double count = static_cast<double>(options_.sector_count);
    double s = angle_rad * sectors_per_rad_;
    // The sweep's angles lie within a turn of 0, so one add or subtract wraps them; anything
    // else goes through floor. No integer division: it would cost more than a ray test.
    if (s < 0.0) s += count;
    if (s >= count) s -= count;
    if (!(s >= 0.0 && s < count)) {
      s -= count * std::floor(s / count);
      if (!(s >= 0.0 && s < count)) s = 0.0;
    }
    const int sector = static_cast<int>(s);
    return sector < options_.sector_count ? sector : options_.sector_count - 1;
  }

  /// Nearest hit of origin + t·dir, 0 ≤ t ≤ max_range_m; angle_rad is dir's angle (to within
  /// 1e-10 rad; sectors are widened by 1e-9 rad to absorb it; the sweep knows it without
  /// atan2). Equal to ray_cast_brute_force bit for bit.
  /// Falls back to grid.cast for a range beyond range_m, an origin outside the table, or a
  /// truncated list.
  [[nodiscard]] RayHit cast(const RaycastGrid& grid, Vec2 origin, Vec2 dir, double angle_rad,
                            double max_range_m) const noexcept;

  /// Nearest hit over several rays from one origin (a sonar beam): min over the rays of their
  /// t, kNoHit when none hits within max_range_m. Equal to the min of the rays' brute-force
  /// hits bit for bit; cheaper than separate casts because a ray stops as soon as its next
  /// bound exceeds the best hit of the whole beam so far.
  [[nodiscard]] double cast_beam(const RaycastGrid& grid, Vec2 origin, std::span<const Vec2> dirs,
                                 std::span<const double> angles_rad, double max_range_m) const noexcept;

  /// Fraction of the tabulated (cell, sector) lists that were truncated (diagnostic).
  [[nodiscard]] double truncated_fraction() const noexcept { return truncated_fraction_; }
  /// Cells that hold lists of their own (the others share the empty block or go to the DDA).
  [[nodiscard]] std::size_t tabulated_cells() const noexcept { return tabulated_cells_; }
  /// Heap memory held [bytes].
  [[nodiscard]] std::size_t memory_bytes() const noexcept {
    return lists_.capacity() * sizeof(Candidate) + cell_block_.capacity() * sizeof(std::uint32_t) +
           segments_.capacity() * sizeof(Segment);
  }

 private:
  struct Candidate {
    std::uint16_t bound_q;  // lower bound on the hit distance for any ray of the family, in bound_unit_m_
    std::uint16_t segment;  // index; end_ (list complete) or end_ + 1 (truncated: bound_q is the next bound)
  };

  [[nodiscard]] double bound_m(const Candidate& c) const noexcept {
    return static_cast<double>(c.bound_q) * bound_unit_m_;  // exact: the unit is a power of two
  }

  SectorTableOptions options_;
  double cell_size_m_ = 0.0;        // side of an origin cell [m]
  double x0_m_ = 0.0, y0_m_ = 0.0;  // lower-left corner of origin cell (0, 0) [m]
  double inv_cell_size_ = 1.0;      // 1 / cell side [1/m]
  double sectors_per_rad_ = 1.0;    // sector_count / 2π
  double bound_unit_m_ = 1.0;       // a bound's unit [m], a power of two
  int columns_ = 0, rows_ = 0;
  std::size_t stride_ = 0;          // candidates per list: list_length + 1
  double truncated_fraction_ = 0.0;
  std::size_t tabulated_cells_ = 0;
  std::uint16_t end_ = 0;           // number of real segments; end_ and end_ + 1 are never-hit sentinels
  std::vector<Segment> segments_;   // the segments by index, then the two sentinels (NaN: no ray hits them)
  std::vector<Candidate> lists_;    // blocks of sector_count lists, each stride_ long: the empty block, the DDA block, then one per tabulated cell
  std::vector<std::uint32_t> cell_block_;  // per cell (row·columns + column): offset of its block in lists_
};

// Inline: the sweep calls it once per sonar, and the call would cost as much as a ray test.
inline double SectorTable::cast_beam(const RaycastGrid& grid, Vec2 origin, std::span<const Vec2> dirs,
                                     std::span<const double> angles_rad, double max_range_m) const noexcept {
  double best = kNoHit;
  const double sx = (origin.x_m - x0_m_) * inv_cell_size_;
  const double sy = (origin.y_m - y0_m_) * inv_cell_size_;
  if (lists_.empty() || !(max_range_m <= options_.range_m) ||
      !(sx >= 0.0 && sx < columns_ && sy >= 0.0 && sy < rows_)) {
    for (const Vec2 dir : dirs) best = std::min(best, grid.cast(origin, dir, max_range_m).t_m);
    return best;
  }
  const std::size_t cell = static_cast<std::size_t>(static_cast<int>(sy)) * static_cast<std::size_t>(columns_) +
                           static_cast<std::size_t>(static_cast<int>(sx));
  const Candidate* const cell_lists = lists_.data() + cell_block_[cell];
  // Phase 1: every ray's first candidate, unconditionally (a sentinel never hits). These tests
  // are independent of each other, so they overlap in the pipeline instead of forming one
  // chain through `best`; most rays are settled by them.
  constexpr std::size_t kMaxRays = 8;
  const std::size_t ray_count = std::min(dirs.size(), kMaxRays);
  const Candidate* lists[kMaxRays];
  for (std::size_t r = 0; r < ray_count; ++r) {
    lists[r] = cell_lists + static_cast<std::size_t>(sector_of(angles_rad[r])) * stride_;
    const double t = ray_segment_t(origin.x_m, origin.y_m, dirs[r].x_m, dirs[r].y_m, segments_[lists[r]->segment]);
    best = (t <= max_range_m && t < best) ? t : best;
  }
  // Phase 2: the rest of each list, while its bounds do not exceed the beam's best.
  for (std::size_t r = 0; r < ray_count; ++r) {
    const Vec2 dir = dirs[r];
    const Candidate* c = lists[r];
    if (c->segment >= end_) {  // the first entry is already a sentinel
      if (c->segment != end_) best = std::min(best, grid.cast(origin, dir, max_range_m, bound_m(*c), best).t_m);
      continue;
    }
    ++c;
    for (std::size_t k = 1; k < stride_; ++k, ++c) {
      // A hit of this ray at or beyond `best` cannot lower the beam's minimum.
      if (bound_m(*c) > best) break;
      if (c->segment >= end_) {
        if (c->segment != end_) best = std::min(best, grid.cast(origin, dir, max_range_m, bound_m(*c), best).t_m);
        break;
      }
      const double t = ray_segment_t(origin.x_m, origin.y_m, dir.x_m, dir.y_m, segments_[c->segment]);
      best = (t <= max_range_m && t < best) ? t : best;
    }
  }
  for (std::size_t r = ray_count; r < dirs.size(); ++r) best = std::min(best, grid.cast(origin, dirs[r], max_range_m).t_m);
  return best;
}

}  // namespace psfc::eval
