// The u_trap family: drawn upright (the start low, heading up, the traps opening down toward
// it, the target above them), then turned to one of four directions, sometimes a little more.
#include <algorithm>
#include <cmath>

#include "generator_layout.hpp"

namespace psfc::eval::generator_detail {

namespace {

// One U in upright coordinates: the mouth at y = mouth_m, the base at y = mouth_m + depth_m.
struct Trap {
  double centre_m = 0.0;  // x of the axis
  double inner_m = 2.0;   // width between the arms at the base
  double mouth_m = 3.0;
  double depth_m = 2.0;
  [[nodiscard]] double left() const noexcept { return centre_m - inner_m / 2.0; }
  [[nodiscard]] double right() const noexcept { return centre_m + inner_m / 2.0; }
  [[nodiscard]] double base() const noexcept { return mouth_m + depth_m; }
};

struct Drawn {
  std::vector<Segment> walls;
  std::vector<std::vector<Vec2>> boxes;
};

// The U's walls with this draw's variations: arms of unequal length, splayed arms (a funnel),
// inward lips at the mouth (a deeper pocket), a box for a base. A trap inside another does not
// splay: its arms would leave a slot beside the outer one's.
void draw_trap(const Trap& t, bool may_splay, Draws& d, Drawn& out) {
  const double lo_left = t.base() - t.depth_m * d.uniform(0.7, 1.0);
  const double lo_right = t.base() - t.depth_m * d.uniform(0.7, 1.0);
  const double splay = may_splay && d.chance(0.35) ? snap_wall(d.uniform(0.1, 0.5)) : 0.0;
  const Vec2 left_top{t.left(), t.base()}, right_top{t.right(), t.base()};
  const Vec2 left_low{snap_wall(t.left() - splay), snap_wall(lo_left)}, right_low{snap_wall(t.right() + splay), snap_wall(lo_right)};
  out.walls.push_back({left_low, left_top});
  out.walls.push_back({right_low, right_top});
  if (splay == 0.0 && t.inner_m >= 2.0 && d.chance(0.3)) {
    const double lip = snap_wall(d.uniform(0.3, std::min(0.6, t.inner_m / 2.0 - 0.6)));
    out.walls.push_back({left_low, {left_low.x_m + lip, left_low.y_m}});
    out.walls.push_back({right_low, {right_low.x_m - lip, right_low.y_m}});
  }
  if (d.chance(0.3)) {
    const double thick = snap_wall(d.uniform(0.3, 0.5));
    out.boxes.push_back({{t.left() - 0.2, t.base()}, {t.right() + 0.2, t.base()}, {t.right() + 0.2, t.base() + thick},
                         {t.left() - 0.2, t.base() + thick}});
  } else {
    out.walls.push_back({left_top, right_top});
  }
}

}  // namespace

std::optional<Layout> build_u_trap(const GeneratorOptions& o, Draws& d) {
  const double c = o.clearance_m;
  const int quarter = d.integer(0, 3);  // drawn before the turn: arguments have no order
  const double extra_rad = d.chance(0.3) ? d.uniform(-20.0, 20.0) * kPi / 180.0 : 0.0;
  const Frame frame(o, quarter, extra_rad);
  const double lw = frame.local_w_m(), lh = frame.local_h_m();

  const Vec2 start{snap_point(d.uniform(0.35 * lw, 0.65 * lw)), snap_point(d.uniform(c + 0.3, std::max(c + 0.4, std::min(2.0, 0.25 * lh))))};
  Trap first;
  first.inner_m = snap_wall(d.uniform(1.8, 3.6));
  first.depth_m = snap_wall(d.uniform(1.5, 3.0));
  first.mouth_m = snap_wall(start.y_m + d.uniform(1.0, 2.2));
  first.centre_m = snap_wall(start.x_m + d.uniform(-0.25, 0.25) * first.inner_m);
  std::vector<Trap> traps = {first};
  const int kind = d.integer(0, 2);  // 0: one trap, 1: two side by side, 2: one inside another
  if (kind == 1) {
    Trap second = first;
    second.inner_m = snap_wall(d.uniform(1.8, 3.6));
    second.depth_m = snap_wall(d.uniform(1.5, 3.0));
    second.mouth_m = snap_wall(first.mouth_m + d.uniform(-0.5, 0.5));
    const double gap = d.chance(0.4) ? 0.0 : snap_wall(d.uniform(0.8, 1.5));  // 0: a shared arm
    const double side = d.chance(0.5) ? 1.0 : -1.0;
    second.centre_m = first.centre_m + side * (first.inner_m / 2.0 + gap + second.inner_m / 2.0);
    traps.push_back(second);
  } else if (kind == 2) {
    Trap outer = first;
    outer.inner_m = first.inner_m + 2.0 * snap_wall(d.uniform(0.9, 1.4));
    outer.mouth_m = snap_wall(first.mouth_m - d.uniform(0.0, 0.6));
    outer.depth_m = first.base() + snap_wall(d.uniform(0.9, 1.5)) - outer.mouth_m;
    traps.push_back(outer);
  }

  Drawn drawn;
  for (std::size_t i = 0; i < traps.size(); ++i) draw_trap(traps[i], !(kind == 2 && i == 0), d, drawn);
  // The target behind a trap: behind the outer one when nested, either one side by side.
  const Trap& behind = kind == 2 ? traps.back() : traps[static_cast<std::size_t>(d.integer(0, static_cast<int>(traps.size()) - 1))];
  const Vec2 target{snap_point(behind.centre_m + d.uniform(-0.5, 0.5) * behind.inner_m),
                    snap_point(behind.base() + 0.5 + c + d.uniform(0.0, 1.5))};

  // A few boxes elsewhere, off the traps (a box across a mouth would close the trap).
  const int box_count = d.integer(1, 1 + static_cast<int>(std::lround(5.0 * o.density)));
  double lo_x = lw, hi_x = 0.0, hi_y = 0.0;
  for (const Trap& t : traps) {
    lo_x = std::min(lo_x, t.left() - 0.6);
    hi_x = std::max(hi_x, t.right() + 0.6);
    hi_y = std::max(hi_y, t.base() + 0.6);
  }
  const Box trap_zone{lo_x - kSlotM, start.y_m, hi_x + kSlotM, hi_y + kSlotM};
  int boxes = 0;
  for (int k = 0; k < box_count; ++k) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double bw = snap_wall(d.uniform(0.3, 1.2)), bh = snap_wall(d.uniform(0.3, 1.2));
      const Box b{snap_wall(d.uniform(0.3, lw - 0.3 - bw)), snap_wall(d.uniform(0.3, lh - 0.3 - bh)), 0.0, 0.0};
      const Box placed{b.x0, b.y0, b.x0 + bw, b.y0 + bh};
      if (box_gap(placed, trap_zone) < kSlotM) continue;
      if (box_gap(placed, {start.x_m, start.y_m, start.x_m, start.y_m}) < c + 0.3) continue;
      if (box_gap(placed, {target.x_m, target.y_m, target.x_m, target.y_m}) < c + 0.3) continue;
      bool apart = true;
      for (const auto& other : drawn.boxes) {
        apart &= box_gap(placed, {other[0].x_m, other[0].y_m, other[2].x_m, other[2].y_m}) >= kSlotM;
      }
      if (!apart) continue;
      drawn.boxes.push_back(placed.polygon());
      ++boxes;
      break;
    }
  }

  Layout l(o);
  for (const Segment& s : drawn.walls) {
    const Segment w{frame.to_field(s.a), frame.to_field(s.b)};
    if (!l.inside(w.a, 0.3) || !l.inside(w.b, 0.3)) return std::nullopt;
    l.walls.push_back(w);
  }
  for (const auto& polygon : drawn.boxes) {
    const std::vector<Vec2> turned = frame.to_field(polygon);
    for (const Vec2& p : turned) {
      if (!l.inside(p)) return std::nullopt;
    }
    l.obstacles.push_back(turned);
  }
  const Vec2 s = frame.to_field(start);
  l.start = {s.x_m, s.y_m, snap_heading(frame.heading(kPi / 2.0 + d.uniform(-0.35, 0.35)))};
  l.targets = {frame.to_field(target)};
  static constexpr const char* kKinds[3] = {"one U-shaped trap", "two U-shaped traps side by side", "a U-shaped trap inside another"};
  l.summary = std::string(kKinds[kind]) + ", " + counted(static_cast<std::size_t>(boxes), "box", "boxes");
  return l;
}

}  // namespace psfc::eval::generator_detail
