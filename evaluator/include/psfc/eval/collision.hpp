// Body/wall overlap (SPEC §2 "collision"): the later rollout reverts the pose to the last free
// one when this is true and counts one collision per contact episode.
#pragma once

#include <span>

#include "psfc/eval/geometry.hpp"
#include "psfc/eval/raycast_grid.hpp"

namespace psfc::eval {

/// Does the closed disc (centre, radius_m) touch or overlap any segment of the grid? Touching
/// (distance exactly radius_m) counts as contact. Looks only at the cells under the disc's
/// bounding box; allocation-free.
[[nodiscard]] bool disc_overlaps_any(const RaycastGrid& grid, Vec2 centre, double radius_m) noexcept;

/// The same over a plain segment list: the reference the grid version is tested against.
[[nodiscard]] bool disc_overlaps_any_brute_force(std::span<const Segment> segments, Vec2 centre,
                                                 double radius_m) noexcept;

}  // namespace psfc::eval
