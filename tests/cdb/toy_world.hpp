#pragma once
// A tiny stand-in for the simulator, independent of libcdb's code: wall segments, a MagellanPro
// disc (r = 0.2 m) with 16 sonars (3 rays over a 15 deg cone, nearest hit, range from the body
// surface clamped to [0.1, 5.0] m), exact unicycle arcs at dt = 0.1 s (SPEC §2). Used to check
// that the behaviours make the robot do what SPEC §4.6 asks of them in closed loop.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "psfc/cdb/percept.hpp"

namespace toy {

inline constexpr double kRadius = 0.2;
inline constexpr double kDt = 0.1;

struct Segment { double x1, y1, x2, y2; };
struct Pose { double x, y, theta; };

// Distance along the ray (ox, oy) + t (dx, dy) to the segment, or infinity.
inline double ray_hit(double ox, double oy, double dx, double dy, const Segment& s) {
  const double ex = s.x2 - s.x1, ey = s.y2 - s.y1;
  const double den = dx * ey - dy * ex;
  if (std::abs(den) < 1e-15) return INFINITY;
  const double wx = s.x1 - ox, wy = s.y1 - oy;
  const double t = (wx * ey - wy * ex) / den;
  const double u = (wx * dy - wy * dx) / den;
  if (t < 0.0 || u < 0.0 || u > 1.0) return INFINITY;
  return t;
}

inline double point_segment_distance(double px, double py, const Segment& s) {
  const double ex = s.x2 - s.x1, ey = s.y2 - s.y1;
  const double len2 = ex * ex + ey * ey;
  double u = len2 > 0 ? ((px - s.x1) * ex + (py - s.y1) * ey) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return std::hypot(px - (s.x1 + u * ex), py - (s.y1 + u * ey));
}

struct World {
  std::vector<Segment> walls;

  double sonar(const Pose& p, int k) const {
    const double bearing = k * 2.0 * std::numbers::pi / 16.0;
    double best = INFINITY;
    for (double off : {-7.5, 0.0, 7.5}) {
      const double a = p.theta + bearing + off * std::numbers::pi / 180.0;
      for (const auto& w : walls) best = std::min(best, ray_hit(p.x, p.y, std::cos(a), std::sin(a), w));
    }
    return std::clamp(best - kRadius, 0.1, 5.0);
  }
  psfc::cdb::Percept percept(const Pose& p, double tx, double ty) const {
    psfc::cdb::Percept out{};
    for (int k = 0; k < 16; ++k) out.sonar_m[k] = sonar(p, k);
    out.x_m = p.x; out.y_m = p.y; out.heading_rad = p.theta;
    out.target_x_m = tx; out.target_y_m = ty;
    return out;
  }
  double clearance(const Pose& p) const {
    double best = INFINITY;
    for (const auto& w : walls) best = std::min(best, point_segment_distance(p.x, p.y, w));
    return best - kRadius;
  }
};

inline Pose advance(const Pose& p, double v, double omega) {
  Pose q = p;
  if (std::abs(omega) < 1e-9) {
    q.x += v * std::cos(p.theta) * kDt;
    q.y += v * std::sin(p.theta) * kDt;
  } else {
    q.x += (v / omega) * (std::sin(p.theta + omega * kDt) - std::sin(p.theta));
    q.y -= (v / omega) * (std::cos(p.theta + omega * kDt) - std::cos(p.theta));
  }
  q.theta = p.theta + omega * kDt;
  return q;
}

}  // namespace toy
