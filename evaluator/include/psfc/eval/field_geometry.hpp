// The geometry of one field (SPEC §3): its size, every segment the robot can see or hit, and
// the ray-cast grid built over them once.
#pragma once

#include <span>
#include <vector>

#include "psfc/eval/geometry.hpp"
#include "psfc/eval/raycast_grid.hpp"
#include "psfc/eval/sector_table.hpp"

namespace psfc::eval {

/// Plain data; build it with make_field_geometry so the grid matches the segments.
struct FieldGeometry {
  /// Heap memory of the segments, the grid and the sector table [bytes].
  [[nodiscard]] std::size_t memory_bytes() const noexcept {
    return segments.capacity() * sizeof(Segment) + grid.memory_bytes() + sonar_table.memory_bytes();
  }

  double width_m = 10.0;          ///< field extent in x, from 0 [m] (SPEC §3 default 10 m: the paper's office)
  double height_m = 10.0;         ///< field extent in y, from 0 [m]
  std::vector<Segment> segments;  ///< the 4 outer walls first (bottom, right, top, left), then the walls, then the obstacles' edges [m]
  RaycastGrid grid;               ///< grid over `segments`; hit indices refer to that list
  SectorTable sonar_table;        ///< fast path for rays up to the sonar range, over the same segments
};

/// Index of the first segment after the 4 outer walls.
inline constexpr int kOuterWallCount = 4;

/// The simulator's limits on one field; a field file beyond them is refused (exit status 2).
/// Each side at most 1 km: the geometry then stays within about 100 MB even for a field of
/// nothing but its outer walls.
inline constexpr double kMaxFieldSideM = 1000.0;
/// Segments in all (outer walls + walls + obstacle edges): the sector table's 16-bit indices.
inline constexpr std::size_t kMaxFieldSegments = SectorTable::kMaxSegments;

/// Builds a field: the outer walls of the width × height rectangle (always present, SPEC §3),
/// the walls, and every obstacle polygon's edges (closed). Throws std::invalid_argument for a
/// non-positive or non-finite size, a side beyond kMaxFieldSideM, more than kMaxFieldSegments
/// segments, or an obstacle with fewer than 3 vertices. Done once per field per run, never per
/// step; memory_bytes() tells what it holds (under 1 MB for a 10 × 10 m office; costs in
/// results/bench-evaluator.md).
[[nodiscard]] FieldGeometry make_field_geometry(double width_m, double height_m,
                                                std::span<const Segment> walls,
                                                std::span<const std::vector<Vec2>> obstacles = {},
                                                GridOptions grid_options = {},
                                                SectorTableOptions table_options = {});

}  // namespace psfc::eval
