#include "psfc/eval/geometry.hpp"

#include <stdexcept>
#include <string>

namespace psfc::eval {

RayHit ray_cast_brute_force(std::span<const Segment> segments, Vec2 origin, Vec2 dir,
                            double max_range_m) noexcept {
  RayHit best;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const double t = ray_segment_t(origin, dir, segments[i]);
    if (t <= max_range_m && t < best.t_m) {  // strict: ties keep the lowest index
      best.t_m = t;
      best.segment = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<Segment> polygon_segments(std::span<const Vec2> vertices) {
  if (vertices.size() < 3) {
    throw std::invalid_argument("polygon_segments: a polygon needs at least 3 vertices, got " +
                                std::to_string(vertices.size()));
  }
  std::vector<Segment> edges;
  edges.reserve(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    edges.push_back({vertices[i], vertices[(i + 1) % vertices.size()]});
  }
  return edges;
}

}  // namespace psfc::eval
