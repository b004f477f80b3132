#include "generator_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace psfc::eval::generator_detail {

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) noexcept {
  return (a.x_m - o.x_m) * (b.y_m - o.y_m) - (a.y_m - o.y_m) * (b.x_m - o.x_m);
}

// Closed segments meet: proper crossings, touching endpoints and collinear overlaps.
bool segments_meet(const Segment& s, const Segment& t) noexcept {
  const double d1 = cross(t.a, t.b, s.a), d2 = cross(t.a, t.b, s.b);
  const double d3 = cross(s.a, s.b, t.a), d4 = cross(s.a, s.b, t.b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](Vec2 p, const Segment& seg) { return point_segment_distance(p, seg) == 0.0; };
  return on(s.a, t) || on(s.b, t) || on(t.a, s) || on(t.b, s);
}

}  // namespace

std::string decimal(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  std::string s = text;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

double segment_distance(const Segment& a, const Segment& b) {
  if (segments_meet(a, b)) return 0.0;
  return std::min({point_segment_distance(a.a, b), point_segment_distance(a.b, b), point_segment_distance(b.a, a),
                   point_segment_distance(b.b, a)});
}

bool inside_convex_polygon(const std::vector<Vec2>& polygon, Vec2 p) {
  bool positive = false, negative = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const double c = cross(polygon[i], polygon[(i + 1) % polygon.size()], p);
    positive |= c > 0.0;
    negative |= c < 0.0;
  }
  return !(positive && negative);
}

double polygon_segment_distance(const std::vector<Vec2>& polygon, const Segment& s) {
  if (inside_convex_polygon(polygon, s.a) || inside_convex_polygon(polygon, s.b)) return 0.0;
  double best = kNoHit;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, segment_distance({polygon[i], polygon[(i + 1) % polygon.size()]}, s));
  }
  return best;
}

double box_gap(const Box& a, const Box& b) {
  const double dx = std::max({0.0, a.x0 - b.x1, b.x0 - a.x1});
  const double dy = std::max({0.0, a.y0 - b.y1, b.y0 - a.y1});
  return euclid(dx, dy);
}

bool fits_among(const Box& b, const std::vector<Box>& boxes) {
  for (const Box& o : boxes) {
    const bool overlap = std::min(b.x1, o.x1) > std::max(b.x0, o.x0) && std::min(b.y1, o.y1) > std::max(b.y0, o.y0);
    const double gap = box_gap(b, o);
    if (overlap || (gap > 0.0 && gap < kSlotM)) return false;
  }
  return true;
}

std::vector<Segment> Layout::outer_walls() const {
  const double w = width_m, h = height_m;
  return {{{0.0, 0.0}, {w, 0.0}}, {{w, 0.0}, {w, h}}, {{w, h}, {0.0, h}}, {{0.0, h}, {0.0, 0.0}}};
}

double Layout::clearance_at(Vec2 p) const {
  double best = std::min({p.x_m, p.y_m, width_m - p.x_m, height_m - p.y_m});
  for (const Segment& s : walls) best = std::min(best, point_segment_distance(p, s));
  for (const auto& polygon : obstacles) {
    if (inside_convex_polygon(polygon, p)) return 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      best = std::min(best, point_segment_distance(p, {polygon[i], polygon[(i + 1) % polygon.size()]}));
    }
  }
  return std::max(best, 0.0);
}

std::optional<Vec2> Layout::free_point(Draws& d, double clearance_m, const Box& region, int tries) const {
  for (int i = 0; i < tries; ++i) {
    const Vec2 p{snap_point(d.uniform(region.x0, region.x1)), snap_point(d.uniform(region.y0, region.y1))};
    if (inside(p) && clearance_at(p) >= clearance_m) return p;
  }
  return std::nullopt;
}

std::optional<Vec2> Layout::point_beside_something(Draws& d, double clearance_m, int tries, const Box* region) const {
  std::vector<Segment> inner = walls;
  for (const auto& polygon : obstacles) {
    for (std::size_t i = 0; i < polygon.size(); ++i) inner.push_back({polygon[i], polygon[(i + 1) % polygon.size()]});
  }
  const std::vector<Segment> outer = outer_walls();
  for (int i = 0; i < tries; ++i) {
    const bool use_outer = inner.empty() || d.chance(0.25);
    const std::vector<Segment>& pool = use_outer ? outer : inner;
    const Segment& s = pool[static_cast<std::size_t>(d.integer(0, static_cast<int>(pool.size()) - 1))];
    const double ex = s.b.x_m - s.a.x_m, ey = s.b.y_m - s.a.y_m, length = euclid(ex, ey);
    if (length == 0.0) continue;
    const double along = d.uniform(0.1, 0.9), offset = clearance_m + d.uniform(0.0, 0.3);
    const double side = d.chance(0.5) ? 1.0 : -1.0;
    // Rounding to 0.01 m can bring the point nearer; the clearance test below decides.
    const Vec2 p{snap_point(s.a.x_m + along * ex - side * offset * ey / length),
                 snap_point(s.a.y_m + along * ey + side * offset * ex / length)};
    if (inside(p) && (!region || region->contains(p)) && clearance_at(p) >= clearance_m) return p;
  }
  return std::nullopt;
}

Vec2 Frame::to_field(Vec2 local) const {
  const double u = local.x_m - local_w_m() / 2.0, v = local.y_m - local_h_m() / 2.0;
  double x = u, y = v;
  switch (quarter & 3) {
    case 1: x = -v, y = u; break;
    case 2: x = -u, y = -v; break;
    case 3: x = v, y = -u; break;
    default: break;
  }
  if (extra_rad != 0.0) {
    const double c = std::cos(extra_rad), s = std::sin(extra_rad);
    const double rx = c * x - s * y, ry = s * x + c * y;
    return {snap_point(rx + field_w_m / 2.0), snap_point(ry + field_h_m / 2.0)};
  }
  // Exact up to the rounding of the shift by the centre, which snapping to 1 mm undoes.
  return {snap_fine(x + field_w_m / 2.0), snap_fine(y + field_h_m / 2.0)};
}

std::vector<Vec2> Frame::to_field(const std::vector<Vec2>& polygon) const {
  std::vector<Vec2> turned;
  for (const Vec2& p : polygon) turned.push_back(to_field(p));
  return turned;
}

Furniture draw_furniture(Draws& d) {
  const double kind = d.uniform();
  if (kind < 0.35) return {snap_wall(d.uniform(1.2, 2.0)), snap_wall(d.uniform(0.6, 0.9))};   // desk
  if (kind < 0.55) return {snap_wall(d.uniform(0.8, 1.8)), snap_wall(d.uniform(0.4, 0.6))};   // cabinet, shelf
  if (kind < 0.70) return {snap_wall(d.uniform(0.8, 1.6)), snap_wall(d.uniform(0.8, 1.2))};   // table
  const double side = snap_wall(d.uniform(0.3, 0.7));                                          // crate, bin
  return {std::max(side, snap_wall(side * d.uniform(1.0, 1.5))), side};
}

}  // namespace psfc::eval::generator_detail
