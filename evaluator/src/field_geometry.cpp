#include "psfc/eval/field_geometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace psfc::eval {

FieldGeometry make_field_geometry(double width_m, double height_m, std::span<const Segment> walls,
                                  std::span<const std::vector<Vec2>> obstacles,
                                  GridOptions grid_options, SectorTableOptions table_options) {
  if (!(width_m > 0.0) || !(height_m > 0.0) || !std::isfinite(width_m) || !std::isfinite(height_m)) {
    throw std::invalid_argument("make_field_geometry: the field size must be positive and finite, got " +
                                std::to_string(width_m) + " x " + std::to_string(height_m));
  }
  if (width_m > kMaxFieldSideM || height_m > kMaxFieldSideM) {
    throw std::invalid_argument("make_field_geometry: each side at most " + std::to_string(kMaxFieldSideM) +
                                " m, got " + std::to_string(width_m) + " x " + std::to_string(height_m));
  }
  std::size_t count = static_cast<std::size_t>(kOuterWallCount) + walls.size();
  for (const auto& polygon : obstacles) count += polygon.size();
  if (count > kMaxFieldSegments) {
    throw std::invalid_argument("make_field_geometry: at most " + std::to_string(kMaxFieldSegments) +
                                " segments (outer walls, walls, obstacle edges), got " + std::to_string(count));
  }
  FieldGeometry field;
  field.width_m = width_m;
  field.height_m = height_m;
  field.segments = {{{0.0, 0.0}, {width_m, 0.0}},
                    {{width_m, 0.0}, {width_m, height_m}},
                    {{width_m, height_m}, {0.0, height_m}},
                    {{0.0, height_m}, {0.0, 0.0}}};
  field.segments.insert(field.segments.end(), walls.begin(), walls.end());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (obstacles[i].size() < 3) {
      throw std::invalid_argument("make_field_geometry: obstacle " + std::to_string(i) +
                                  " needs at least 3 vertices, got " + std::to_string(obstacles[i].size()));
    }
    const std::vector<Segment> edges = polygon_segments(obstacles[i]);
    field.segments.insert(field.segments.end(), edges.begin(), edges.end());
  }
  field.grid = RaycastGrid(field.segments, grid_options);
  field.sonar_table = SectorTable(field.segments, field.grid, table_options);
  return field;
}

}  // namespace psfc::eval
