// The pillars family: drawn upright (the start along the bottom, the first target along the top,
// further targets alternating), pillars over the whole field but off the start and targets,
// then turned to one of four directions.
#include <algorithm>
#include <cmath>

#include "generator_layout.hpp"

namespace psfc::eval::generator_detail {

namespace {

struct Pillar {
  Vec2 centre;
  double size_m = 0.2;  // side of a square, diameter of a round pillar
};

std::vector<Vec2> pillar_polygon(const Pillar& p, Draws& d) {
  const double half = p.size_m / 2.0;
  const double shape = d.uniform();
  if (shape < 0.45) return Box{p.centre.x_m - half, p.centre.y_m - half, p.centre.x_m + half, p.centre.y_m + half}.polygon();
  const bool round = shape >= 0.65;
  const int corners = round ? 8 : 4;
  const double turn = round ? kPi / 8.0 : d.uniform(0.1, kPi / 2.0 - 0.1);
  const double radius = round ? half : half * std::numbers::sqrt2;
  std::vector<Vec2> polygon;
  for (int k = 0; k < corners; ++k) {
    const double a = turn + k * 2.0 * kPi / corners;
    polygon.push_back({p.centre.x_m + radius * std::cos(a), p.centre.y_m + radius * std::sin(a)});
  }
  return polygon;
}

}  // namespace

std::optional<Layout> build_pillars(const GeneratorOptions& o, Draws& d) {
  const double c = o.clearance_m;
  const Frame frame(o, d.integer(0, 3), 0.0);
  const double lw = frame.local_w_m(), lh = frame.local_h_m();

  auto near_side = [&](bool far) {
    const double y = far ? d.uniform(lh - c - 0.8, lh - c - 0.1) : d.uniform(c + 0.1, c + 0.8);
    return Vec2{snap_point(d.uniform(c + 0.3, lw - c - 0.3)), snap_point(y)};
  };
  const Vec2 start = near_side(false);
  std::vector<Vec2> targets;
  const int target_count = o.target_count > 0 ? o.target_count : 1;
  for (int t = 0; t < target_count; ++t) targets.push_back(near_side(t % 2 == 0));

  const double per_m2 = 0.04 + 0.56 * o.density;
  const bool grid = d.chance(0.5);
  std::vector<Vec2> centres;
  if (grid) {
    const double pitch = 1.0 / std::sqrt(per_m2);
    const double phase_x = d.uniform(0.0, pitch), phase_y = d.uniform(0.0, pitch);
    for (double gy = 0.5 + phase_y; gy < lh - 0.5; gy += pitch) {
      for (double gx = 0.5 + phase_x; gx < lw - 0.5; gx += pitch) {
        const Vec2 p{gx + d.uniform(-0.3, 0.3) * pitch, gy + d.uniform(-0.3, 0.3) * pitch};
        if (!d.chance(0.12)) centres.push_back(p);
      }
    }
  } else {
    const int count = static_cast<int>(std::lround(per_m2 * lw * lh));
    for (int k = 0; k < count; ++k) centres.push_back({d.uniform(0.5, lw - 0.5), d.uniform(0.5, lh - 0.5)});
  }

  std::vector<Pillar> pillars;
  std::vector<std::vector<Vec2>> polygons;
  for (const Vec2& centre : centres) {
    const Pillar p{{snap_point(centre.x_m), snap_point(centre.y_m)}, snap_point(d.uniform(0.15, 0.4))};
    std::vector<Vec2> polygon = pillar_polygon(p, d);
    // Pillars never touch: a turned square reaches √2 · half its side from its centre.
    bool fits = std::all_of(pillars.begin(), pillars.end(), [&](const Pillar& q) {
      return euclid(p.centre.x_m - q.centre.x_m, p.centre.y_m - q.centre.y_m) >= 0.71 * (p.size_m + q.size_m) + 0.1;
    });
    for (const Vec2& v : polygon) fits &= v.x_m >= 0.3 && v.y_m >= 0.3 && v.x_m <= lw - 0.3 && v.y_m <= lh - 0.3;
    fits &= polygon_segment_distance(polygon, {start, start}) >= c + 0.02;
    for (const Vec2& t : targets) fits &= polygon_segment_distance(polygon, {t, t}) >= c + 0.02;
    if (!fits) continue;
    pillars.push_back(p);
    polygons.push_back(std::move(polygon));
  }

  Layout l(o);
  for (const auto& polygon : polygons) l.obstacles.push_back(frame.to_field(polygon));
  const Vec2 s = frame.to_field(start);
  l.start = {s.x_m, s.y_m, snap_heading(frame.heading(kPi / 2.0 + d.uniform(-0.5, 0.5)))};
  for (const Vec2& t : targets) l.targets.push_back(frame.to_field(t));
  l.summary = counted(pillars.size(), "pillar", "pillars") + (grid ? " on a jittered grid, " : " at random, ") +
              counted(static_cast<std::size_t>(target_count), "target", "targets");
  return l;
}

}  // namespace psfc::eval::generator_detail
