// The rooms family: the field split again and again (the largest rooms most likely) by walls
// with doors, then furnished; start and targets in different rooms. Every split wall spans its
// room and has a door, so every room is reachable from every other.
#include <algorithm>
#include <cmath>

#include "generator_layout.hpp"

namespace psfc::eval::generator_detail {

namespace {

struct SplitWall {
  bool vertical = true;       // x = at (vertical) or y = at
  double at_m = 0.0;
  double from_m = 0.0, to_m = 0.0;  // extent along the wall
  std::vector<double> doors_m;      // door centres along the wall
};

Vec2 wall_point(const SplitWall& s, double along_m) {
  return s.vertical ? Vec2{s.at_m, snap_fine(along_m)} : Vec2{snap_fine(along_m), s.at_m};
}

// A new wall ending on a wall of its room must not end in (or beside) that wall's door.
bool clear_of_doors(const std::vector<SplitWall>& walls, bool vertical, double at_m, double from_m, double to_m,
                    double door_width_m) {
  for (const SplitWall& s : walls) {
    if (s.vertical == vertical || (s.at_m != from_m && s.at_m != to_m) || at_m < s.from_m || at_m > s.to_m) continue;
    for (const double door : s.doors_m) {
      if (std::abs(at_m - door) < door_width_m / 2.0 + 0.35) return false;
    }
  }
  return true;
}

// Splits `room` in two across its longer side, or returns false.
bool split(const Box& room, const GeneratorOptions& o, Draws& d, double least_side_m, std::vector<SplitWall>& walls,
           Box& first, Box& second) {
  const double dw = o.door_width_m;
  bool vertical = room.width() > 1.25 * room.height() ? true : room.height() > 1.25 * room.width() ? false : d.chance(0.5);
  if ((vertical ? room.width() : room.height()) < 2.0 * least_side_m) vertical = !vertical;
  const double lo = vertical ? room.x0 : room.y0, hi = vertical ? room.x1 : room.y1;
  const double from = vertical ? room.y0 : room.x0, to = vertical ? room.y1 : room.x1;
  if (hi - lo < 2.0 * least_side_m || to - from < dw + 0.7) return false;
  for (int attempt = 0; attempt < 12; ++attempt) {
    const double at = snap_wall(lo + (hi - lo) * d.uniform(0.35, 0.65));
    if (at - lo < least_side_m || hi - at < least_side_m) continue;
    if (!clear_of_doors(walls, vertical, at, from, to, dw)) continue;
    SplitWall wall{vertical, at, from, to, {}};
    const double door_lo = from + 0.35 + dw / 2.0, door_hi = to - 0.35 - dw / 2.0;
    const double door = std::clamp(snap_wall(d.uniform(door_lo, door_hi)), door_lo, door_hi);
    wall.doors_m.push_back(door);
    if (to - from >= 2.0 * dw + 3.0 && d.chance(0.25)) {  // a second door: rooms joined twice make loops
      const double other = std::clamp(snap_wall(d.uniform(door_lo, door_hi)), door_lo, door_hi);
      if (std::abs(other - door) >= dw + 1.0) wall.doors_m.push_back(other);
    }
    std::sort(wall.doors_m.begin(), wall.doors_m.end());
    walls.push_back(wall);
    first = vertical ? Box{room.x0, room.y0, at, room.y1} : Box{room.x0, room.y0, room.x1, at};
    second = vertical ? Box{at, room.y0, room.x1, room.y1} : Box{room.x0, at, room.x1, room.y1};
    return true;
  }
  return false;
}

// Furniture inside `room`, against one of its walls or free, never near a door.
bool furnish(const Box& room, const std::vector<Vec2>& doors, double door_width_m, Draws& d, std::vector<Box>& boxes) {
  const Furniture f = draw_furniture(d);
  Box b;
  const int side = d.integer(0, 4);  // 0..3: against that wall (bottom, right, top, left); 4: free
  const bool along_x = side == 4 ? d.chance(0.5) : side % 2 == 0;
  const double bw = along_x ? f.long_m : f.deep_m, bh = along_x ? f.deep_m : f.long_m;
  if (bw + (side == 4 ? 2 * kSlotM : 0.0) > room.width() || bh + (side == 4 ? 2 * kSlotM : 0.0) > room.height()) return false;
  const double inset = side == 4 ? kSlotM : 0.0;
  const double x0 = snap_wall(d.uniform(room.x0 + inset, room.x1 - inset - bw));
  const double y0 = snap_wall(d.uniform(room.y0 + inset, room.y1 - inset - bh));
  switch (side) {
    case 0: b = {x0, room.y0, x0 + bw, room.y0 + bh}; break;
    case 1: b = {room.x1 - bw, y0, room.x1, y0 + bh}; break;
    case 2: b = {x0, room.y1 - bh, x0 + bw, room.y1}; break;
    case 3: b = {room.x0, y0, room.x0 + bw, y0 + bh}; break;
    default: b = {x0, y0, x0 + bw, y0 + bh}; break;
  }
  if (b.x0 < room.x0 || b.y0 < room.y0 || b.x1 > room.x1 || b.y1 > room.y1) return false;
  for (const double gap : {b.x0 - room.x0, b.y0 - room.y0, room.x1 - b.x1, room.y1 - b.y1}) {
    if (gap != 0.0 && gap < kSlotM) return false;
  }
  for (const Vec2& door : doors) {
    if (box_gap(b, {door.x_m, door.y_m, door.x_m, door.y_m}) < door_width_m / 2.0 + 0.7) return false;
  }
  if (!fits_among(b, boxes)) return false;
  boxes.push_back(b);
  return true;
}

}  // namespace

std::optional<Layout> build_rooms(const GeneratorOptions& o, Draws& d) {
  Layout l(o);
  const double c = o.clearance_m, dw = o.door_width_m;
  const double least_side_m = std::max(2.0 * c + 0.8, 2.0);
  const int wanted = o.room_count > 0 ? o.room_count : d.integer(2, 6);

  std::vector<Box> rooms = {{0.0, 0.0, o.width_m, o.height_m}};
  std::vector<SplitWall> walls;
  int refusals = 0;
  while (static_cast<int>(rooms.size()) < wanted) {
    // The larger a room, the likelier it is split.
    double total = 0.0;
    for (const Box& r : rooms) total += r.width() * r.height();
    double pick = d.uniform(0.0, total);
    std::size_t which = 0;
    while (which + 1 < rooms.size() && pick >= rooms[which].width() * rooms[which].height()) {
      pick -= rooms[which].width() * rooms[which].height();
      ++which;
    }
    Box first, second;
    if (!split(rooms[which], o, d, least_side_m, walls, first, second)) {
      if (++refusals > 30) return std::nullopt;
      continue;
    }
    rooms[which] = first;
    rooms.push_back(second);
  }

  std::vector<Vec2> doors;
  for (const SplitWall& s : walls) {
    double cursor = s.from_m;
    for (const double door : s.doors_m) {
      doors.push_back(wall_point(s, door));
      l.walls.push_back({wall_point(s, cursor), wall_point(s, door - dw / 2.0)});
      cursor = door + dw / 2.0;
    }
    l.walls.push_back({wall_point(s, cursor), wall_point(s, s.to_m)});
  }

  std::vector<Box> boxes;
  for (const Box& room : rooms) {
    const int count = static_cast<int>(std::lround(o.density * room.width() * room.height() / 6.0 * d.uniform(0.5, 1.5)));
    for (int k = 0; k < count; ++k) {
      for (int attempt = 0; attempt < 15 && !furnish(room, doors, dw, d, boxes); ++attempt) {
      }
    }
  }
  for (const Box& b : boxes) l.obstacles.push_back(b.polygon());

  int room = d.integer(0, static_cast<int>(rooms.size()) - 1);
  const std::optional<Vec2> start = l.free_point(d, c, rooms[static_cast<std::size_t>(room)]);
  if (!start) return std::nullopt;
  l.start = {start->x_m, start->y_m, snap_heading(d.uniform(-kPi, kPi))};
  const int target_count = o.target_count > 0 ? o.target_count : 1;
  for (int t = 0; t < target_count; ++t) {
    int next = d.integer(0, static_cast<int>(rooms.size()) - 2);
    if (next >= room) ++next;  // another room than the one the robot is in
    // Half the time against a wall or a piece of furniture of that room.
    const Box& in = rooms[static_cast<std::size_t>(next)];
    std::optional<Vec2> target = d.chance(0.5) ? l.point_beside_something(d, c, 60, &in) : std::nullopt;
    if (!target) target = l.free_point(d, c, in);
    if (!target) return std::nullopt;
    l.targets.push_back(*target);
    room = next;
  }
  l.summary = counted(rooms.size(), "room", "rooms") + ", " + counted(doors.size(), "door", "doors") + " of " + decimal(dw) +
              " m, " + counted(boxes.size(), "box", "boxes") + ", " + counted(static_cast<std::size_t>(target_count), "target", "targets");
  return l;
}

}  // namespace psfc::eval::generator_detail
