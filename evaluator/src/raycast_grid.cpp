#include "psfc/eval/raycast_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace psfc::eval {
namespace {

// Relative size of the insertion margin: far above the rounding of the intersection and of the
// DDA's boundary crossings (~1e-15 relative), far below any cell size.
constexpr double kMarginRelative = 1e-9;
// Upper bound on cells, so a tiny cell size on a large field cannot exhaust memory.
constexpr double kMaxCells = 1 << 22;

// Does the closed segment touch the closed box [x_lo, x_hi] × [y_lo, y_hi]? The caller has
// already checked that the bounding boxes overlap; what remains of the separating-axis test is
// the segment's normal: the box is missed only when all four corners lie strictly on one side.
bool segment_touches_box(const Segment& s, double x_lo, double y_lo, double x_hi, double y_hi) {
  const double ex = s.b.x_m - s.a.x_m, ey = s.b.y_m - s.a.y_m;
  auto side = [&](double cx, double cy) {
    return ex * (cy - s.a.y_m) - ey * (cx - s.a.x_m);  // cross(e, c − a)
  };
  const double c00 = side(x_lo, y_lo);
  const double c10 = side(x_hi, y_lo);
  const double c01 = side(x_lo, y_hi);
  const double c11 = side(x_hi, y_hi);
  const bool all_positive = c00 > 0.0 && c10 > 0.0 && c01 > 0.0 && c11 > 0.0;
  const bool all_negative = c00 < 0.0 && c10 < 0.0 && c01 < 0.0 && c11 < 0.0;
  return !(all_positive || all_negative);
}

}  // namespace

double RaycastGrid::automatic_cell_size_m(std::size_t segment_count, double width_m,
                                          double height_m) noexcept {
  // Measured with bench-eval (BM_SweepCellSize): a sparse 10x10 m office (50 segments) casts
  // fastest with ~1 m cells, a dense one (400) with ~0.25-0.35 m; 0.7·sqrt(area per segment)
  // lands there, clamped so that neither the traversal nor the cell lists blow up.
  const double per_segment_m2 = width_m * height_m / static_cast<double>(std::max<std::size_t>(segment_count, 1));
  return std::clamp(0.7 * std::sqrt(per_segment_m2), 0.25, 1.0);
}

RaycastGrid::RaycastGrid(std::span<const Segment> segments, GridOptions options)
    : segment_count_(segments.size()) {
  if (!(options.cell_size_m >= 0.0) || !std::isfinite(options.cell_size_m)) {
    throw std::invalid_argument("RaycastGrid: cell_size_m must be finite and >= 0 (0 = automatic), got " +
                                std::to_string(options.cell_size_m));
  }
  if (segments.empty()) return;
  double x_lo = segments[0].a.x_m, x_hi = x_lo, y_lo = segments[0].a.y_m, y_hi = y_lo;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    for (const Vec2& p : {segments[i].a, segments[i].b}) {
      if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) {
        throw std::invalid_argument("RaycastGrid: segment " + std::to_string(i) +
                                    " has a non-finite coordinate");
      }
      x_lo = std::min(x_lo, p.x_m);
      x_hi = std::max(x_hi, p.x_m);
      y_lo = std::min(y_lo, p.y_m);
      y_hi = std::max(y_hi, p.y_m);
    }
  }
  const double magnitude = std::max({1.0, std::fabs(x_lo), std::fabs(x_hi), std::fabs(y_lo),
                                     std::fabs(y_hi), x_hi - x_lo, y_hi - y_lo});
  margin_m_ = kMarginRelative * magnitude;
  // Pad the bounds so that segments on the border (the outer walls) lie strictly inside.
  const double pad_m = 4.0 * margin_m_;
  x0_m_ = x_lo - pad_m;
  y0_m_ = y_lo - pad_m;
  const double width_m = (x_hi - x_lo) + 2.0 * pad_m;
  const double height_m = (y_hi - y_lo) + 2.0 * pad_m;
  cell_size_m_ = options.cell_size_m > 0.0
                     ? options.cell_size_m
                     : automatic_cell_size_m(segments.size(), width_m, height_m);
  cell_size_m_ = std::max(cell_size_m_, std::sqrt(width_m * height_m / kMaxCells));
  inv_cell_size_ = 1.0 / cell_size_m_;
  columns_ = std::max(1, static_cast<int>(std::ceil(width_m * inv_cell_size_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height_m * inv_cell_size_)));

  // Two passes over the supercover of every segment: count per cell, then fill (CSR layout).
  const std::size_t cell_count = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  std::vector<std::uint32_t> count(cell_count + 1, 0);
  auto for_each_cell = [&](const Segment& e, auto&& visit) {
    const double sx_lo = std::min(e.a.x_m, e.b.x_m) - margin_m_;
    const double sx_hi = std::max(e.a.x_m, e.b.x_m) + margin_m_;
    const double sy_lo = std::min(e.a.y_m, e.b.y_m) - margin_m_;
    const double sy_hi = std::max(e.a.y_m, e.b.y_m) + margin_m_;
    const int c_lo = column_of(sx_lo), c_hi = column_of(sx_hi);
    const int r_lo = row_of(sy_lo), r_hi = row_of(sy_hi);
    for (int r = r_lo; r <= r_hi; ++r) {
      for (int c = c_lo; c <= c_hi; ++c) {
        const double bx_lo = x0_m_ + c * cell_size_m_ - margin_m_;
        const double by_lo = y0_m_ + r * cell_size_m_ - margin_m_;
        const double bx_hi = x0_m_ + (c + 1) * cell_size_m_ + margin_m_;
        const double by_hi = y0_m_ + (r + 1) * cell_size_m_ + margin_m_;
        if (segment_touches_box(e, bx_lo, by_lo, bx_hi, by_hi)) {
          visit(static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_) +
                static_cast<std::size_t>(c));
        }
      }
    }
  };
  for (const Segment& s : segments) for_each_cell(s, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cell_count; ++c) count[c + 1] += count[c];
  cell_begin_ = count;
  entries_.resize(cell_begin_[cell_count]);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    for_each_cell(segments[i], [&](std::size_t c) {
      entries_[count[c]++] = {segments[i], static_cast<std::uint32_t>(i)};
    });
  }
}

int RaycastGrid::column_of(double x_m) const noexcept {
  const double c = std::floor((x_m - x0_m_) * inv_cell_size_);
  return c < 0.0 ? 0 : (c >= columns_ ? columns_ - 1 : static_cast<int>(c));
}

int RaycastGrid::row_of(double y_m) const noexcept {
  const double r = std::floor((y_m - y0_m_) * inv_cell_size_);
  return r < 0.0 ? 0 : (r >= rows_ ? rows_ - 1 : static_cast<int>(r));
}

RayHit RaycastGrid::cast(Vec2 origin, Vec2 dir, double max_range_m, double from_t_m,
                         double known_best_m) const noexcept {
  RayHit best;
  if (columns_ == 0 || !(max_range_m >= 0.0)) return best;
  const double ox = origin.x_m, oy = origin.y_m, dx = dir.x_m, dy = dir.y_m;
  const double gx_hi = x0_m_ + columns_ * cell_size_m_;
  const double gy_hi = y0_m_ + rows_ * cell_size_m_;
  const double inv_dx = 1.0 / dx, inv_dy = 1.0 / dy;  // ±inf for an axis-parallel ray

  // Start cell. The usual case, an origin inside the grid and the whole ray wanted, needs no
  // clipping; otherwise clip the ray to the grid's box (slabs), since outside it there are no
  // segments, and to from_t_m. Starting mid-ray is exact: a segment hit at t ≥ from_t_m is hit
  // in a cell the traversal visits, and rounding of the start point (~1e-15 m) stays far
  // inside the cells' insertion margin.
  double sx = (ox - x0_m_) * inv_cell_size_, sy = (oy - y0_m_) * inv_cell_size_;
  if (!(ox >= x0_m_ && ox <= gx_hi && oy >= y0_m_ && oy <= gy_hi) || from_t_m > 0.0) {
    double t_enter = from_t_m > 0.0 ? from_t_m : 0.0, t_leave = max_range_m;
    auto slab = [&](double o, double d, double inv, double lo, double hi) {
      if (d == 0.0) {
        if (o < lo || o > hi) t_enter = kNoHit;
        return;
      }
      double t0 = (lo - o) * inv, t1 = (hi - o) * inv;
      if (t0 > t1) std::swap(t0, t1);
      t_enter = std::max(t_enter, t0);
      t_leave = std::min(t_leave, t1);
    };
    slab(ox, dx, inv_dx, x0_m_, gx_hi);
    slab(oy, dy, inv_dy, y0_m_, gy_hi);
    if (t_enter > t_leave + margin_m_) return best;
    sx = (ox + t_enter * dx - x0_m_) * inv_cell_size_;
    sy = (oy + t_enter * dy - y0_m_) * inv_cell_size_;
  }
  // Truncation is floor here: values below 0 are clamped first.
  int cx = sx <= 0.0 ? 0 : (sx >= columns_ ? columns_ - 1 : static_cast<int>(sx));
  int cy = sy <= 0.0 ? 0 : (sy >= rows_ ? rows_ - 1 : static_cast<int>(sy));

  // DDA state: the t at which the ray crosses the next column / row boundary.
  const int step_x = dx > 0.0 ? 1 : -1;
  const int step_y = dy > 0.0 ? 1 : -1;
  const double t_delta_x = dx != 0.0 ? cell_size_m_ * std::fabs(inv_dx) : kNoHit;
  const double t_delta_y = dy != 0.0 ? cell_size_m_ * std::fabs(inv_dy) : kNoHit;
  double t_next_x = dx != 0.0 ? (x0_m_ + (cx + (dx > 0.0 ? 1 : 0)) * cell_size_m_ - ox) * inv_dx : kNoHit;
  double t_next_y = dy != 0.0 ? (y0_m_ + (cy + (dy > 0.0 ? 1 : 0)) * cell_size_m_ - oy) * inv_dy : kNoHit;
  const double t_stop = max_range_m + margin_m_;

  // Mailbox: the last segments tested on this ray, so a wall spanning consecutive cells is
  // tested once. Bounded: once full, the oldest slot is overwritten and a repeat is simply
  // retested (harmless for a min).
  constexpr unsigned kMailbox = 8;
  std::uint32_t tested[kMailbox] = {~0u, ~0u, ~0u, ~0u, ~0u, ~0u, ~0u, ~0u};
  unsigned next_slot = 0;

  const Entry* const entries = entries_.data();
  const std::uint32_t* const begin = cell_begin_.data();
  const std::size_t stride = static_cast<std::size_t>(columns_);
  for (;;) {
    const std::size_t c = static_cast<std::size_t>(cy) * stride + static_cast<std::size_t>(cx);
    for (const Entry* e = entries + begin[c], *end = entries + begin[c + 1]; e != end; ++e) {
      bool seen = false;
      for (unsigned k = 0; k < kMailbox; ++k) seen |= tested[k] == e->index;
      if (seen) continue;
      tested[next_slot++ % kMailbox] = e->index;
      const double t = ray_segment_t(ox, oy, dx, dy, e->wall);
      if (t <= max_range_m &&
          (t < best.t_m || (t == best.t_m && static_cast<int>(e->index) < best.segment))) {
        best.t_m = t;
        best.segment = static_cast<int>(e->index);
      }
    }
    const double t_exit = std::min(t_next_x, t_next_y);
    // Conservative early exit: every segment not yet tested is hit, if at all, at t ≥ t_exit
    // minus rounding, so a best hit (ours or the caller's) below t_exit − margin cannot be
    // beaten or tied.
    const double settled = best.t_m < known_best_m ? best.t_m : known_best_m;
    if (settled < t_exit - margin_m_ || t_exit > t_stop) return best;
    if (t_next_x < t_next_y) {
      cx += step_x;
      if (static_cast<unsigned>(cx) >= static_cast<unsigned>(columns_)) return best;
      t_next_x += t_delta_x;
    } else {
      cy += step_y;
      if (static_cast<unsigned>(cy) >= static_cast<unsigned>(rows_)) return best;
      t_next_y += t_delta_y;
    }
  }
}

}  // namespace psfc::eval
