#include "psfc/eval/sector_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace psfc::eval {
namespace {

// Sectors are widened by this angle on both sides [rad]: far above the rounding of a ray's
// angle (heading + fixed offset, ~1e-15 rad), far below a sector.
constexpr double kSectorSlackRad = 1e-9;

struct Box {
  double x_lo, y_lo, x_hi, y_hi;  // [m]
};

// The part s ∈ [s_lo, s_hi] of segment a + s·e whose projection on axis n lies in [lo, hi].
// Returns false when nothing is left.
bool clip_to_slab(const Segment& seg, double nx, double ny, double lo, double hi, double& s_lo,
                  double& s_hi) {
  const double pa = seg.a.x_m * nx + seg.a.y_m * ny;
  const double pe = (seg.b.x_m - seg.a.x_m) * nx + (seg.b.y_m - seg.a.y_m) * ny;
  if (pe == 0.0) return pa >= lo && pa <= hi && s_lo <= s_hi;
  double s0 = (lo - pa) / pe, s1 = (hi - pa) / pe;
  if (s0 > s1) std::swap(s0, s1);
  s_lo = std::max(s_lo, s0);
  s_hi = std::min(s_hi, s1);
  return s_lo <= s_hi;
}

Segment sub_segment(const Segment& seg, double s_lo, double s_hi) {
  const double ex = seg.b.x_m - seg.a.x_m, ey = seg.b.y_m - seg.a.y_m;
  return {{seg.a.x_m + s_lo * ex, seg.a.y_m + s_lo * ey}, {seg.a.x_m + s_hi * ex, seg.a.y_m + s_hi * ey}};
}

double point_box_distance(Vec2 p, const Box& b) {
  const double dx = std::max({b.x_lo - p.x_m, 0.0, p.x_m - b.x_hi});
  const double dy = std::max({b.y_lo - p.y_m, 0.0, p.y_m - b.y_hi});
  return std::sqrt(dx * dx + dy * dy);
}

// Distance between a closed box and a closed segment: 0 when they meet, otherwise attained at
// a segment endpoint or a box corner.
double box_segment_distance(const Box& b, const Segment& seg) {
  double s_lo = 0.0, s_hi = 1.0;
  if (clip_to_slab(seg, 1.0, 0.0, b.x_lo, b.x_hi, s_lo, s_hi) &&
      clip_to_slab(seg, 0.0, 1.0, b.y_lo, b.y_hi, s_lo, s_hi)) {
    return 0.0;
  }
  double d = std::min(point_box_distance(seg.a, b), point_box_distance(seg.b, b));
  for (const Vec2 corner : {Vec2{b.x_lo, b.y_lo}, Vec2{b.x_hi, b.y_lo}, Vec2{b.x_lo, b.y_hi}, Vec2{b.x_hi, b.y_hi}}) {
    d = std::min(d, point_segment_distance(corner, seg));
  }
  return d;
}

// The reach of rays from a box into one sector: box ⊕ triangle {0, R'·u0, R'·u1}, as the
// intersection of slabs over its five edge directions.
struct SectorReach {
  std::array<double, 5> nx, ny;          // axes: x, y, normals of u0 and u1, the bisector
  std::array<double, 5> tri_lo, tri_hi;  // the triangle's projection on each axis [m]
};

float float_at_most(double value) {
  float f = static_cast<float>(value);
  if (static_cast<double>(f) > value) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

SectorTable::SectorTable(std::span<const Segment> segments, const RaycastGrid& grid, SectorTableOptions options)
    : options_(options) {
  if (!(options.range_m > 0.0) || !std::isfinite(options.range_m) || !(options.cell_size_m > 0.0) ||
      !std::isfinite(options.cell_size_m) || options.sector_count < 3 || options.list_length < 2) {
    throw std::invalid_argument(
        "SectorTable: range_m and cell_size_m must be positive and finite, sector_count >= 3, list_length >= 2");
  }
  const int sector_count = options.sector_count;
  sectors_per_rad_ = sector_count / (2.0 * std::numbers::pi);
  if (!options.enabled || segments.empty() || grid.columns() == 0) return;

  const double margin = grid.margin_m();
  const double h = options.cell_size_m;
  x0_m_ = grid.origin().x_m;
  y0_m_ = grid.origin().y_m;
  inv_cell_size_ = 1.0 / h;
  columns_ = std::max(1, static_cast<int>(std::ceil(grid.columns() * grid.cell_size_m() / h)));
  rows_ = std::max(1, static_cast<int>(std::ceil(grid.rows() * grid.cell_size_m() / h)));
  stride_ = static_cast<std::size_t>(options.list_length) + 1;
  segments_.assign(segments.begin(), segments.end());
  end_ = static_cast<std::uint32_t>(segments_.size());
  // Sentinels: ray_segment_t on NaN endpoints gives NaN, which fails `t <= max_range`.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  segments_.push_back({{nan, nan}, {nan, nan}});
  segments_.push_back({{nan, nan}, {nan, nan}});

  const double sector_rad = 2.0 * std::numbers::pi / sector_count;
  const double reach_m = (options.range_m + margin) / std::cos(0.5 * sector_rad + kSectorSlackRad);
  std::vector<SectorReach> reach(static_cast<std::size_t>(sector_count));
  for (int m = 0; m < sector_count; ++m) {
    const double a0 = m * sector_rad - kSectorSlackRad, a1 = (m + 1) * sector_rad + kSectorSlackRad;
    const double u0x = std::cos(a0), u0y = std::sin(a0), u1x = std::cos(a1), u1y = std::sin(a1);
    SectorReach& r = reach[static_cast<std::size_t>(m)];
    r.nx = {1.0, 0.0, -u0y, -u1y, std::cos(0.5 * (a0 + a1))};
    r.ny = {0.0, 1.0, u0x, u1x, std::sin(0.5 * (a0 + a1))};
    for (std::size_t k = 0; k < 5; ++k) {
      const double p0 = reach_m * (u0x * r.nx[k] + u0y * r.ny[k]);
      const double p1 = reach_m * (u1x * r.nx[k] + u1y * r.ny[k]);
      r.tri_lo[k] = std::min({0.0, p0, p1});
      r.tri_hi[k] = std::max({0.0, p0, p1});
    }
  }

  const std::size_t list_count =
      static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_) * static_cast<std::size_t>(sector_count);
  lists_.assign(list_count * stride_, Candidate{std::numeric_limits<float>::infinity(), end_});
  struct Found {
    double bound_m;
    std::uint32_t segment;
  };
  std::vector<std::vector<Found>> found(static_cast<std::size_t>(sector_count));
  std::size_t truncated = 0;

  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < columns_; ++col) {
      const Box box{x0_m_ + col * h - margin, y0_m_ + row * h - margin, x0_m_ + (col + 1) * h + margin,
                    y0_m_ + (row + 1) * h + margin};
      for (auto& f : found) f.clear();
      for (std::size_t i = 0; i < end_; ++i) {
        const Segment& seg = segments_[i];
        const double distance = box_segment_distance(box, seg);
        if (distance > options.range_m + margin) continue;
        // Sectors holding a direction from a point of the box to a point of the segment: the
        // angular span of (segment endpoints − box corners), all sectors when they touch.
        int first = 0, last = sector_count - 1;
        if (distance > margin) {
          const std::array<Vec2, 4> corners = {Vec2{box.x_lo, box.y_lo}, Vec2{box.x_hi, box.y_lo},
                                               Vec2{box.x_lo, box.y_hi}, Vec2{box.x_hi, box.y_hi}};
          const Vec2 ref{seg.a.x_m - corners[0].x_m, seg.a.y_m - corners[0].y_m};
          const double ref_angle = std::atan2(ref.y_m, ref.x_m);
          double lo = 0.0, hi = 0.0;
          for (const Vec2 end : {seg.a, seg.b}) {
            for (const Vec2 c : corners) {
              const Vec2 p{end.x_m - c.x_m, end.y_m - c.y_m};
              const double rel = std::atan2(ref.x_m * p.y_m - ref.y_m * p.x_m, ref.x_m * p.x_m + ref.y_m * p.y_m);
              lo = std::min(lo, rel);
              hi = std::max(hi, rel);
            }
          }
          first = static_cast<int>(std::floor((ref_angle + lo - kSectorSlackRad) / sector_rad));
          last = static_cast<int>(std::floor((ref_angle + hi + kSectorSlackRad) / sector_rad));
          if (last - first + 1 >= sector_count) first = 0, last = sector_count - 1;
        }
        for (int s = first; s <= last; ++s) {
          const int m = ((s % sector_count) + sector_count) % sector_count;
          const SectorReach& r = reach[static_cast<std::size_t>(m)];
          // Clip the segment to box ⊕ triangle; what remains is where a ray of this family can
          // hit it, and its distance from the box bounds every such hit from below.
          double s_lo = 0.0, s_hi = 1.0;
          bool inside = true;
          for (std::size_t k = 0; k < 5 && inside; ++k) {
            const double box_lo = std::min({box.x_lo * r.nx[k] + box.y_lo * r.ny[k], box.x_hi * r.nx[k] + box.y_lo * r.ny[k],
                                            box.x_lo * r.nx[k] + box.y_hi * r.ny[k], box.x_hi * r.nx[k] + box.y_hi * r.ny[k]});
            const double box_hi = std::max({box.x_lo * r.nx[k] + box.y_lo * r.ny[k], box.x_hi * r.nx[k] + box.y_lo * r.ny[k],
                                            box.x_lo * r.nx[k] + box.y_hi * r.ny[k], box.x_hi * r.nx[k] + box.y_hi * r.ny[k]});
            inside = clip_to_slab(seg, r.nx[k], r.ny[k], box_lo + r.tri_lo[k] - margin, box_hi + r.tri_hi[k] + margin,
                                  s_lo, s_hi);
          }
          if (!inside) continue;
          const double bound = box_segment_distance(box, sub_segment(seg, s_lo, s_hi)) - margin;
          found[static_cast<std::size_t>(m)].push_back({bound, static_cast<std::uint32_t>(i)});
        }
      }
      for (int m = 0; m < sector_count; ++m) {
        std::vector<Found>& f = found[static_cast<std::size_t>(m)];
        std::sort(f.begin(), f.end(), [](const Found& x, const Found& y) {
          return x.bound_m < y.bound_m || (x.bound_m == y.bound_m && x.segment < y.segment);
        });
        Candidate* list = lists_.data() +
                          ((static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(col)) *
                               static_cast<std::size_t>(sector_count) + static_cast<std::size_t>(m)) * stride_;
        const std::size_t kept = std::min(f.size(), stride_ - 1);
        for (std::size_t k = 0; k < kept; ++k) list[k] = {float_at_most(f[k].bound_m), f[k].segment};
        if (f.size() > kept) {
          list[stride_ - 1] = {float_at_most(f[kept].bound_m), end_ + 1};
          ++truncated;
        }
      }
    }
  }
  truncated_fraction_ = static_cast<double>(truncated) / static_cast<double>(list_count);
}

RayHit SectorTable::cast(const RaycastGrid& grid, Vec2 origin, Vec2 dir, double angle_rad,
                         double max_range_m) const noexcept {
  if (lists_.empty() || !(max_range_m <= options_.range_m)) return grid.cast(origin, dir, max_range_m);
  const double sx = (origin.x_m - x0_m_) * inv_cell_size_;
  const double sy = (origin.y_m - y0_m_) * inv_cell_size_;
  if (!(sx >= 0.0 && sx < columns_ && sy >= 0.0 && sy < rows_)) return grid.cast(origin, dir, max_range_m);
  const std::size_t cell = static_cast<std::size_t>(static_cast<int>(sy)) * static_cast<std::size_t>(columns_) +
                           static_cast<std::size_t>(static_cast<int>(sx));
  const Candidate* c =
      lists_.data() + (cell * static_cast<std::size_t>(options_.sector_count) + static_cast<std::size_t>(sector_of(angle_rad))) * stride_;
  RayHit best;
  auto test = [&](const Candidate& candidate) {
    const double t = ray_segment_t(origin.x_m, origin.y_m, dir.x_m, dir.y_m, segments_[candidate.segment]);
    const int index = static_cast<int>(candidate.segment);
    const bool better = (t <= max_range_m) & ((t < best.t_m) | ((t == best.t_m) & (index < best.segment)));
    best.t_m = better ? t : best.t_m;
    best.segment = better ? index : best.segment;
  };
  for (std::size_t k = 0; k < stride_; ++k) {
    // Every later candidate's bound is at least this one's: none can beat or tie the best.
    if (static_cast<double>(c[k].bound_m) > best.t_m) return best;
    if (c[k].segment >= end_) {
      if (c[k].segment == end_) return best;
      return grid.cast(origin, dir, max_range_m);  // truncated list: the exact DDA decides
    }
    test(c[k]);
  }
  return best;
}

}  // namespace psfc::eval
