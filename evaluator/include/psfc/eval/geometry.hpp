// Plane geometry of the simulator (SPEC §2): points, wall segments, the exact ray/segment
// intersection that every sonar ray and the brute-force reference use, point/segment distance.
//
// All coordinates are in metres in the field frame (x right, y up, angles counter-clockwise).
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace psfc::eval {

/// A point or a vector in the field frame.
struct Vec2 {
  double x_m = 0.0;  ///< x coordinate [m]
  double y_m = 0.0;  ///< y coordinate [m]
};

/// A wall or obstacle edge, the closed set of points a + s·(b − a) for s in [0, 1].
struct Segment {
  Vec2 a;  ///< first endpoint [m]
  Vec2 b;  ///< second endpoint [m]
};

/// "No hit": the value every ray query returns when nothing is hit within range.
inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// Distance t [m] along the ray origin + t·dir (dir a unit vector, so t is metres) to where it
/// meets the closed segment, or kNoHit. This is the reference every ray cast must equal bit for
/// bit.
///
/// Method: the signed sides of the endpoints, σ_a = cross(dir, a − o) and σ_b = cross(dir, b − o),
/// and their projections t_a = dot(a − o, dir), t_b = dot(b − o, dir). The ray's line meets the
/// segment iff σ_a and σ_b do not have the same strict sign, and then
/// t = (t_a·(−σ_b) + t_b·σ_a) / (σ_a − σ_b), a convex combination of t_a and t_b (weights
/// −σ_b, σ_a ≥ 0). Unlike cross(w, e) / cross(dir, e), this never divides by a near-zero
/// determinant: for any angle, however grazing, the point o + t·dir lies within rounding
/// (~1e-15 m) of the segment, which is what lets the grid's supercover and the sector table
/// prove that no hit is missed.
///
/// Defined behaviour:
/// - The segment is closed: an endpoint exactly on the ray's line (σ = 0) counts; a crossing at
///   t = 0 (the origin on the segment) counts.
/// - A crossing behind the origin (t < 0) is a miss.
/// - Parallel, off the line (σ_a = σ_b ≠ 0): miss.
/// - Collinear (σ_a = σ_b = 0 exactly): the ray runs along the wall and hits its nearest point
///   ahead, t = max(0, min(t_a, t_b)); a miss when both endpoints are behind. A zero-length
///   segment exactly on the ray is a point hit the same way.
/// - The result is never −0.
/// Compiled without FMA contraction (-ffp-contract=off), so every caller gets the same bits.
[[nodiscard]] inline double ray_segment_t(double ox_m, double oy_m, double dx, double dy,
                                          const Segment& s) noexcept {
  const double ax = s.a.x_m - ox_m, ay = s.a.y_m - oy_m;
  const double bx = s.b.x_m - ox_m, by = s.b.y_m - oy_m;
  const double side_a = dx * ay - dy * ax;
  const double side_b = dx * by - dy * bx;
  const double t_a = ax * dx + ay * dy;
  const double t_b = bx * dx + by * dy;
  if (side_a == side_b) [[unlikely]] {  // parallel (equal sides) or collinear (both 0)
    if (side_a != 0.0 || (t_a < 0.0 && t_b < 0.0)) return kNoHit;
    const double t_near = t_a < t_b ? t_a : t_b;
    return t_near > 0.0 ? t_near : 0.0;
  }
  // Computed for hits and misses alike, then selected: no branch to mispredict on the outcome.
  // Numerator and denominator are independent, so the division starts as early as possible.
  const double t = (t_a * -side_b + t_b * side_a) / (side_a - side_b);
  const bool same_side = (side_a > 0.0 && side_b > 0.0) | (side_a < 0.0 && side_b < 0.0);
  const bool miss = same_side | (t < 0.0);
  return miss ? kNoHit : t + 0.0;  // + 0.0: −0 → +0
}

[[nodiscard]] inline double ray_segment_t(Vec2 origin, Vec2 dir, const Segment& s) noexcept {
  return ray_segment_t(origin.x_m, origin.y_m, dir.x_m, dir.y_m, s);
}

/// Result of a nearest-hit query: distance and which segment (lowest index among equal t).
struct RayHit {
  double t_m = kNoHit;  ///< distance along the unit direction [m], kNoHit when nothing in range
  int segment = -1;     ///< index of the hit segment in the field's segment list, −1 when none
};

/// Nearest hit over all segments with t ≤ max_range_m: the brute-force reference the grid must
/// equal (min over t, ties to the lowest index).
[[nodiscard]] RayHit ray_cast_brute_force(std::span<const Segment> segments, Vec2 origin, Vec2 dir,
                                          double max_range_m) noexcept;

/// Squared distance [m²] from point p to the closed segment.
[[nodiscard]] inline double point_segment_distance_sq(double px_m, double py_m,
                                                      const Segment& s) noexcept {
  const double qx = px_m - s.a.x_m, qy = py_m - s.a.y_m;
  const double ex = s.b.x_m - s.a.x_m, ey = s.b.y_m - s.a.y_m;
  const double len_sq = ex * ex + ey * ey;
  const double along = qx * ex + qy * ey;
  if (along <= 0.0 || len_sq == 0.0) return qx * qx + qy * qy;  // nearest point: a
  if (along >= len_sq) {                                         // nearest point: b
    const double rx = px_m - s.b.x_m, ry = py_m - s.b.y_m;
    return rx * rx + ry * ry;
  }
  const double cross = qx * ey - qy * ex;  // |q × e| = distance · |e|
  return cross * cross / len_sq;
}

/// Distance [m] from point p to the closed segment.
[[nodiscard]] inline double point_segment_distance(Vec2 p, const Segment& s) noexcept {
  return std::sqrt(point_segment_distance_sq(p.x_m, p.y_m, s));
}

/// The edges of a closed polygon: vertex i to vertex i+1, and the last back to the first.
/// Throws std::invalid_argument for fewer than 3 vertices (SPEC §3: obstacles are polygons).
[[nodiscard]] std::vector<Segment> polygon_segments(std::span<const Vec2> vertices);

}  // namespace psfc::eval
