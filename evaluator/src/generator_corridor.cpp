// The corridor family: a centre line of 2 to 4 axis-aligned legs, walls offset on both sides
// (mitred at the bends), closed behind the start, closed or open at the far end, with cabinets
// along the walls and recesses in them.
#include <algorithm>
#include <cmath>

#include "generator_layout.hpp"

namespace psfc::eval::generator_detail {

namespace {

struct Dir {
  int x = 1, y = 0;  // a unit axis direction
};
Dir left_of(Dir d) noexcept { return {-d.y, d.x}; }
Vec2 step(Vec2 p, Dir d, double length_m) noexcept { return {p.x_m + d.x * length_m, p.y_m + d.y * length_m}; }
Vec2 along(Vec2 p, Dir d, double length_m, Dir side, double offset_m) noexcept {
  return {p.x_m + d.x * length_m + side.x * offset_m, p.y_m + d.y * length_m + side.y * offset_m};
}
Vec2 fine(Vec2 p) { return {snap_fine(p.x_m), snap_fine(p.y_m)}; }
double angle_of(Dir d) noexcept { return d.x > 0 ? 0.0 : d.x < 0 ? kPi : d.y > 0 ? kPi / 2.0 : -kPi / 2.0; }

// The centre line, or nothing when the legs leave the field or come near each other.
std::vector<Vec2> draw_centre_line(const GeneratorOptions& o, Draws& d, std::vector<Dir>& dirs) {
  const double w = o.corridor_width_m, c = o.clearance_m;
  const double inset = w / 2.0 + 0.35;  // walls and recesses stay off the outer walls
  const int bends = d.integer(1, 3);
  std::vector<Vec2> points = {{snap_wall(d.uniform(inset, o.width_m - inset)), snap_wall(d.uniform(inset, o.height_m - inset))}};
  static constexpr Dir kDirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  Dir dir = kDirs[d.integer(0, 3)];
  dirs.clear();
  // How far the centre line may run from p along d before its walls come near the outer walls.
  auto room = [&](Vec2 p, Dir toward) {
    if (toward.x > 0) return o.width_m - inset - p.x_m;
    if (toward.x < 0) return p.x_m - inset;
    return toward.y > 0 ? o.height_m - inset - p.y_m : p.y_m - inset;
  };
  const double longest = std::max(7.0, 0.5 * std::max(o.width_m, o.height_m));
  double total = 0.0;
  for (int leg = 0; leg <= bends; ++leg) {
    const bool end_leg = leg == 0 || leg == bends;
    const double least = end_leg ? c + 1.6 : w + 0.8;
    const double most = std::min(longest, room(points.back(), dir));
    if (most < least) return {};
    // Legs use much of the room there is, so the corridor crosses the field.
    const double length = std::clamp(snap_wall(least + (most - least) * d.uniform(0.4, 1.0)), least, most);
    points.push_back(step(points.back(), dir, length));
    dirs.push_back(dir);
    total += length;
    // Usually toward the side with more room.
    const Dir left = left_of(dir), right = left_of(left_of(left));
    const bool left_roomier = room(points.back(), left) >= room(points.back(), right);
    dir = d.chance(0.75) == left_roomier ? left : right;
  }
  if (total < 0.8 * std::min(o.width_m, o.height_m)) return {};
  // Legs that are not neighbours keep a wall's thickness of room between their walls.
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    for (std::size_t j = i + 2; j + 1 < points.size(); ++j) {
      if (segment_distance({points[i], points[i + 1]}, {points[j], points[j + 1]}) < w + kSlotM) return {};
    }
  }
  return points;
}

struct Feature {
  double from_m = 0.0, to_m = 0.0;  // along the wall from its first corner
  double depth_m = 0.0;             // recess depth outward, or cabinet depth inward
  bool recess = false;
};

}  // namespace

std::optional<Layout> build_corridor(const GeneratorOptions& o, Draws& d) {
  Layout l(o);
  const double w = o.corridor_width_m, half = w / 2.0, c = o.clearance_m;
  std::vector<Dir> dirs;
  const std::vector<Vec2> centre = draw_centre_line(o, d, dirs);
  if (centre.empty()) return std::nullopt;
  const std::size_t legs = dirs.size();
  const bool open_end = d.chance(0.5);

  // Start near the closed end, facing along the corridor; the target near the far end (closed)
  // or out of it (open), up to a half turn round the corner of its walls.
  const double lateral = std::max(0.0, half - c);
  const Dir first = dirs.front(), last = dirs.back();
  const Vec2 s = along(centre.front(), first, c + 0.15 + d.uniform(0.0, 0.3), left_of(first), d.uniform(-lateral, lateral));
  l.start = {snap_point(s.x_m), snap_point(s.y_m), snap_heading(angle_of(first) + d.uniform(-0.25, 0.25))};
  Vec2 target;
  if (open_end) {
    const double angle = angle_of(last) + d.uniform(-2.2, 2.2), distance = d.uniform(0.8, 2.5);
    target = {centre.back().x_m + distance * std::cos(angle), centre.back().y_m + distance * std::sin(angle)};
  } else {
    target = along(centre.back(), last, -(c + 0.15 + d.uniform(0.0, 0.4)), left_of(last), d.uniform(-lateral, lateral));
  }
  l.targets = {{snap_point(target.x_m), snap_point(target.y_m)}};

  // Features on each side of each leg, away from the bends, the start and the target.
  int cabinets = 0, recesses = 0;
  const double cabinet_room = w - 2.0 * 0.25 - 0.25;  // what a cabinet may take and leave a way past
  for (std::size_t leg = 0; leg < legs; ++leg) {
    const Vec2 a = centre[leg], b = centre[leg + 1];
    const double length = euclid(b.x_m - a.x_m, b.y_m - a.y_m);
    for (const int side : {1, -1}) {
      const Dir normal = side > 0 ? left_of(dirs[leg]) : left_of(left_of(left_of(dirs[leg])));
      std::vector<Feature> features;
      const int count = static_cast<int>(o.density * length / 2.0 + d.uniform());
      for (int k = 0; k < count; ++k) {
        Feature f;
        f.recess = d.chance(0.4);
        const double size = f.recess ? snap_wall(d.uniform(0.8, 1.4)) : snap_wall(d.uniform(0.5, 1.2));
        f.depth_m = f.recess ? snap_wall(d.uniform(0.3, 0.7)) : snap_wall(d.uniform(0.25, std::min(0.5, cabinet_room)));
        if (!f.recess && f.depth_m > cabinet_room) continue;
        const double off_bends = 0.75 * w + 0.2;
        if (length - 2.0 * off_bends - size < 0.0) continue;
        f.from_m = snap_wall(d.uniform(off_bends, length - off_bends - size));
        f.to_m = f.from_m + size;
        bool fits = true;
        for (const Feature& g : features) fits &= f.to_m + 0.3 <= g.from_m || g.to_m + 0.3 <= f.from_m;
        // Keep the start and the target their clearance: nothing within reach of them.
        for (const Vec2 p : {Vec2{l.start.x_m, l.start.y_m}, l.targets.front()}) {
          const Vec2 p0 = along(a, dirs[leg], f.from_m, normal, half), p1 = along(a, dirs[leg], f.to_m, normal, half);
          fits &= segment_distance({p0, p1}, {p, p}) >= c + 0.6;
        }
        if (f.recess) {  // the recess must stay in the field and off the other legs
          const Vec2 q0 = along(a, dirs[leg], f.from_m, normal, half + f.depth_m);
          const Vec2 q1 = along(a, dirs[leg], f.to_m, normal, half + f.depth_m);
          fits &= l.inside(q0, 0.05) && l.inside(q1, 0.05);
          for (std::size_t other = 0; other < legs && fits; ++other) {
            if (other == leg) continue;
            fits &= segment_distance({q0, q1}, {centre[other], centre[other + 1]}) >= half + 0.45;
          }
        }
        if (fits) features.push_back(f);
      }
      std::sort(features.begin(), features.end(), [](const Feature& x, const Feature& y) { return x.from_m < y.from_m; });

      // The wall from corner to corner, cut where recesses open; cabinets stand against it.
      auto corner = [&](std::size_t at) {
        if (at == 0 || at == legs) return along(centre[at], dirs[at == 0 ? 0 : legs - 1], 0.0, normal, half);
        const Dir in = dirs[at - 1], out = dirs[at];
        const Dir n_in = side > 0 ? left_of(in) : left_of(left_of(left_of(in)));
        const Dir n_out = side > 0 ? left_of(out) : left_of(left_of(left_of(out)));
        return Vec2{centre[at].x_m + half * (n_in.x + n_out.x), centre[at].y_m + half * (n_in.y + n_out.y)};
      };
      const Vec2 wall_a = corner(leg), wall_b = corner(leg + 1);
      // Position along this wall of a point `t` along the centre line.
      const double shift = (wall_a.x_m - a.x_m) * dirs[leg].x + (wall_a.y_m - a.y_m) * dirs[leg].y;
      const double wall_length = euclid(wall_b.x_m - wall_a.x_m, wall_b.y_m - wall_a.y_m);
      double cursor = 0.0;
      auto point_at = [&](double t, double offset) { return fine(along(wall_a, dirs[leg], t, normal, offset)); };
      for (const Feature& f : features) {
        const double from = f.from_m - shift, to = f.to_m - shift;
        if (f.recess) {
          if (from > cursor) l.walls.push_back({point_at(cursor, 0.0), point_at(from, 0.0)});
          l.walls.push_back({point_at(from, 0.0), point_at(from, f.depth_m)});
          l.walls.push_back({point_at(from, f.depth_m), point_at(to, f.depth_m)});
          l.walls.push_back({point_at(to, f.depth_m), point_at(to, 0.0)});
          cursor = to;
          ++recesses;
        } else {
          const Vec2 p0 = point_at(from, 0.0), p1 = point_at(to, -f.depth_m);
          l.obstacles.push_back(Box{std::min(p0.x_m, p1.x_m), std::min(p0.y_m, p1.y_m), std::max(p0.x_m, p1.x_m),
                                    std::max(p0.y_m, p1.y_m)}.polygon());
          ++cabinets;
        }
      }
      if (wall_length > cursor) l.walls.push_back({point_at(cursor, 0.0), point_at(wall_length, 0.0)});
    }
  }
  const Dir n0 = left_of(first);
  l.walls.push_back({fine(along(centre.front(), first, 0.0, n0, half)), fine(along(centre.front(), first, 0.0, n0, -half))});
  if (!open_end) {
    const Dir n1 = left_of(last);
    l.walls.push_back({fine(along(centre.back(), last, 0.0, n1, half)), fine(along(centre.back(), last, 0.0, n1, -half))});
  }
  l.summary = counted(legs - 1, "bend", "bends") + ", width " + decimal(w) + " m, " + (open_end ? "open" : "closed") +
              " far end, " + counted(static_cast<std::size_t>(cabinets), "cabinet", "cabinets") + ", " +
              counted(static_cast<std::size_t>(recesses), "recess", "recesses");
  return l;
}

}  // namespace psfc::eval::generator_detail
