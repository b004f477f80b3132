// The office and tour families: inner walls, then furniture, then the start and the targets.
#include <algorithm>
#include <cmath>

#include "generator_layout.hpp"

namespace psfc::eval::generator_detail {

namespace {

bool horizontal(const Segment& s) noexcept { return s.a.y_m == s.b.y_m; }

double boundary_distance(const Layout& l, Vec2 p) noexcept {
  return std::min({p.x_m, p.y_m, l.width_m - p.x_m, l.height_m - p.y_m});
}

// A wall end either meets the outer wall or leaves a passage a robot takes without scraping,
// as wide as a door; walls keep as much room between them.
bool good_end(const Layout& l, Vec2 p) noexcept {
  const double b = boundary_distance(l, p);
  return b == 0.0 || b >= 0.9;
}

// One inner wall as one or two axis-aligned pieces: attached to an outer wall (sometimes with an
// L bend), a T onto an existing inner wall (`parent`), or free-standing.
std::vector<Segment> draw_inner_wall(const Layout& l, Draws& d, int& parent) {
  const double w = l.width_m, h = l.height_m;
  const double kind = d.uniform();
  parent = -1;
  if (kind < 0.15 && !l.walls.empty()) {
    parent = d.integer(0, static_cast<int>(l.walls.size()) - 1);
    const Segment& p = l.walls[static_cast<std::size_t>(parent)];
    const double t = d.uniform(0.25, 0.75);
    const Vec2 at{snap_wall(p.a.x_m + t * (p.b.x_m - p.a.x_m)), snap_wall(p.a.y_m + t * (p.b.y_m - p.a.y_m))};
    const double length = snap_wall(d.uniform(1.0, 3.5)) * (d.chance(0.5) ? 1.0 : -1.0);
    return {{at, horizontal(p) ? Vec2{at.x_m, at.y_m + length} : Vec2{at.x_m + length, at.y_m}}};
  }
  if (kind < 0.70) {
    const int side = d.integer(0, 3);  // bottom, right, top, left; the wall runs inward
    const double along = side % 2 == 0 ? w : h, depth = side % 2 == 0 ? h : w;
    const double at = snap_wall(d.uniform(1.0, along - 1.0));
    const double length = snap_wall(d.uniform(1.5, std::max(1.6, 0.65 * depth)));
    Segment first;
    switch (side) {
      case 0: first = {{at, 0.0}, {at, length}}; break;
      case 1: first = {{w, at}, {w - length, at}}; break;
      case 2: first = {{at, h}, {at, h - length}}; break;
      default: first = {{0.0, at}, {length, at}}; break;
    }
    if (!d.chance(0.3)) return {first};
    const double bend = snap_wall(d.uniform(1.0, 3.0)) * (d.chance(0.5) ? 1.0 : -1.0);
    const Vec2 corner = first.b;
    const Vec2 end = horizontal(first) ? Vec2{corner.x_m, corner.y_m + bend} : Vec2{corner.x_m + bend, corner.y_m};
    return {first, {corner, end}};
  }
  const bool across = d.chance(0.5);
  const double length = snap_wall(d.uniform(1.5, 4.0));
  const double half_x = across ? length / 2.0 : 0.0, half_y = across ? 0.0 : length / 2.0;
  if (w - 1.8 < 2 * half_x || h - 1.8 < 2 * half_y) return {};
  const Vec2 c{snap_wall(d.uniform(0.9 + half_x, w - 0.9 - half_x)), snap_wall(d.uniform(0.9 + half_y, h - 0.9 - half_y))};
  return {{{snap_wall(c.x_m - half_x), snap_wall(c.y_m - half_y)}, {snap_wall(c.x_m + half_x), snap_wall(c.y_m + half_y)}}};
}

bool wall_fits(const Layout& l, const std::vector<Segment>& pieces, int parent) {
  if (pieces.empty()) return false;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Segment& s = pieces[k];
    if (!l.inside(s.a) || !l.inside(s.b)) return false;
    if (!good_end(l, s.b) || (k == 0 && parent < 0 && !good_end(l, s.a))) return false;
    for (std::size_t i = 0; i < l.walls.size(); ++i) {
      if (k == 0 && static_cast<int>(i) == parent) continue;
      if (segment_distance(s, l.walls[i]) < 0.9) return false;  // as wide as a door
    }
  }
  return true;
}

// Boxes either touch (flush, or desks side by side) or leave a slot-free gap; they never overlap.
bool box_fits(const Layout& l, const std::vector<Box>& boxes, const Box& b, int parent_wall) {
  if (b.x0 < 0.0 || b.y0 < 0.0 || b.x1 > l.width_m || b.y1 > l.height_m) return false;
  for (const double gap : {b.x0, b.y0, l.width_m - b.x1, l.height_m - b.y1}) {
    if (gap != 0.0 && gap < kSlotM) return false;
  }
  const std::vector<Vec2> polygon = b.polygon();
  for (std::size_t i = 0; i < l.walls.size(); ++i) {
    if (static_cast<int>(i) == parent_wall) continue;
    if (polygon_segment_distance(polygon, l.walls[i]) < kSlotM) return false;
  }
  if (!fits_among(b, boxes)) return false;
  return true;
}

// A piece of furniture flush against an outer or inner wall, or free-standing.
Box draw_box(const Layout& l, Draws& d, int& parent_wall) {
  const double w = l.width_m, h = l.height_m;
  const Furniture f = draw_furniture(d);
  parent_wall = -1;
  if (d.chance(0.5)) {
    if (!l.walls.empty() && d.chance(0.35)) {
      parent_wall = d.integer(0, static_cast<int>(l.walls.size()) - 1);
      const Segment& s = l.walls[static_cast<std::size_t>(parent_wall)];
      const bool above = d.chance(0.5);
      if (horizontal(s)) {
        const double lo = std::min(s.a.x_m, s.b.x_m), hi = std::max(s.a.x_m, s.b.x_m);
        if (hi - lo < f.long_m) return {};
        const double x0 = snap_wall(d.uniform(lo, hi - f.long_m));
        return above ? Box{x0, s.a.y_m, x0 + f.long_m, s.a.y_m + f.deep_m} : Box{x0, s.a.y_m - f.deep_m, x0 + f.long_m, s.a.y_m};
      }
      const double lo = std::min(s.a.y_m, s.b.y_m), hi = std::max(s.a.y_m, s.b.y_m);
      if (hi - lo < f.long_m) return {};
      const double y0 = snap_wall(d.uniform(lo, hi - f.long_m));
      return above ? Box{s.a.x_m, y0, s.a.x_m + f.deep_m, y0 + f.long_m} : Box{s.a.x_m - f.deep_m, y0, s.a.x_m, y0 + f.long_m};
    }
    const int side = d.integer(0, 3);
    if (side % 2 == 0) {
      const double x0 = snap_wall(d.uniform(0.0, w - f.long_m));
      return side == 0 ? Box{x0, 0.0, x0 + f.long_m, f.deep_m} : Box{x0, h - f.deep_m, x0 + f.long_m, h};
    }
    const double y0 = snap_wall(d.uniform(0.0, h - f.long_m));
    return side == 3 ? Box{0.0, y0, f.deep_m, y0 + f.long_m} : Box{w - f.deep_m, y0, w, y0 + f.long_m};
  }
  const bool along_x = d.chance(0.5);
  const double bw = along_x ? f.long_m : f.deep_m, bh = along_x ? f.deep_m : f.long_m;
  const double x0 = snap_wall(d.uniform(kSlotM, std::max(kSlotM, w - kSlotM - bw)));
  const double y0 = snap_wall(d.uniform(kSlotM, std::max(kSlotM, h - kSlotM - bh)));
  return {x0, y0, x0 + bw, y0 + bh};
}

}  // namespace

std::optional<Layout> build_office(const GeneratorOptions& o, Draws& d, bool tour) {
  Layout l(o);
  const double area_scale = o.width_m * o.height_m / 100.0;
  const double c = o.clearance_m;

  const int wall_count = static_cast<int>(std::lround(area_scale * (0.5 + 3.0 * o.density) * d.uniform(0.5, 1.5)));
  int walls_made = 0;
  for (int k = 0; k < wall_count; ++k) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      int parent = -1;
      const std::vector<Segment> pieces = draw_inner_wall(l, d, parent);
      if (!wall_fits(l, pieces, parent)) continue;
      l.walls.insert(l.walls.end(), pieces.begin(), pieces.end());
      ++walls_made;
      break;
    }
  }

  const int box_count = static_cast<int>(std::lround(area_scale * (2.0 + 10.0 * o.density) * d.uniform(0.6, 1.4)));
  std::vector<Box> boxes;
  for (int k = 0; k < box_count; ++k) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      int parent_wall = -1;
      const Box b = draw_box(l, d, parent_wall);
      if (b.width() <= 0.0 || !box_fits(l, boxes, b, parent_wall)) continue;
      boxes.push_back(b);
      l.obstacles.push_back(b.polygon());
      break;
    }
  }

  const Box everywhere{0.0, 0.0, o.width_m, o.height_m};
  const std::optional<Vec2> start = l.free_point(d, c, everywhere);
  if (!start) return std::nullopt;
  l.start = {start->x_m, start->y_m, snap_heading(d.uniform(-kPi, kPi))};

  const int target_count = o.target_count > 0 ? o.target_count : (tour ? d.integer(3, 5) : d.integer(1, 2));
  // Far enough that something usually stands between; a tour's stops are spread out.
  const double least_leg_m = tour ? 2.5 : std::min(3.5, 0.35 * std::min(o.width_m, o.height_m));
  Vec2 previous = *start;
  for (int t = 0; t < target_count; ++t) {
    std::optional<Vec2> target;
    for (int attempt = 0; attempt < 150 && !target; ++attempt) {
      const std::optional<Vec2> p = d.chance(0.5) ? l.point_beside_something(d, c, 1) : l.free_point(d, c, everywhere, 1);
      if (!p || euclid(p->x_m - previous.x_m, p->y_m - previous.y_m) < least_leg_m) continue;
      const bool crowded = std::any_of(l.targets.begin(), l.targets.end(), [&](const Vec2& q) {
        return euclid(p->x_m - q.x_m, p->y_m - q.y_m) < 1.5;
      });
      if (!crowded) target = p;
    }
    if (!target) return std::nullopt;
    l.targets.push_back(*target);
    previous = *target;
  }
  l.summary = counted(static_cast<std::size_t>(walls_made), "inner wall", "inner walls") + ", " +
              counted(boxes.size(), "box", "boxes") + ", " + counted(static_cast<std::size_t>(target_count), "target", "targets");
  return l;
}

}  // namespace psfc::eval::generator_detail
