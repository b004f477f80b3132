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
  double width_m = 10.0;          ///< field extent in x, from 0 [m] (SPEC §3 default 10 m: the paper's office)
  double height_m = 10.0;         ///< field extent in y, from 0 [m]
  std::vector<Segment> segments;  ///< the 4 outer walls first (bottom, right, top, left), then the walls, then the obstacles' edges [m]
  RaycastGrid grid;               ///< grid over `segments`; hit indices refer to that list
  SectorTable sonar_table;        ///< fast path for rays up to the sonar range, over the same segments
};

/// Index of the first segment after the 4 outer walls.
inline constexpr int kOuterWallCount = 4;

/// Builds a field: the outer walls of the width × height rectangle (always present, SPEC §3),
/// the walls, and every obstacle polygon's edges (closed). Throws std::invalid_argument for a
/// non-positive or non-finite size or an obstacle with fewer than 3 vertices. Cost, measured on a
/// 10x10 m office: ~30 ms (50 segments) to ~230 ms (400 segments), ~4.3 MB for the sector table
/// with the default options; done once per field per run, never per step.
[[nodiscard]] FieldGeometry make_field_geometry(double width_m, double height_m,
                                                std::span<const Segment> walls,
                                                std::span<const std::vector<Vec2>> obstacles = {},
                                                GridOptions grid_options = {},
                                                SectorTableOptions table_options = {});

}  // namespace psfc::eval
