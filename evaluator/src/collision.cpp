#include "psfc/eval/collision.hpp"

namespace psfc::eval {

bool disc_overlaps_any(const RaycastGrid& grid, Vec2 centre, double radius_m) noexcept {
  if (grid.columns() == 0) return false;
  // Every point within radius_m of the centre is in the disc's bounding box, and every segment
  // touching a cell is in that cell (supercover), so these cells hold every candidate.
  const double reach_m = radius_m + grid.margin_m();
  const int c_lo = grid.column_of(centre.x_m - reach_m), c_hi = grid.column_of(centre.x_m + reach_m);
  const int r_lo = grid.row_of(centre.y_m - reach_m), r_hi = grid.row_of(centre.y_m + reach_m);
  const double radius_sq = radius_m * radius_m;
  for (int r = r_lo; r <= r_hi; ++r) {
    for (int c = c_lo; c <= c_hi; ++c) {
      for (const RaycastGrid::Entry& entry : grid.cell(c, r)) {
        if (point_segment_distance_sq(centre.x_m, centre.y_m, entry.wall) <= radius_sq) return true;
      }
    }
  }
  return false;
}

bool disc_overlaps_any_brute_force(std::span<const Segment> segments, Vec2 centre,
                                   double radius_m) noexcept {
  const double radius_sq = radius_m * radius_m;
  for (const Segment& s : segments) {
    if (point_segment_distance_sq(centre.x_m, centre.y_m, s) <= radius_sq) return true;
  }
  return false;
}

}  // namespace psfc::eval
