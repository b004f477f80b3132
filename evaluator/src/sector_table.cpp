#include "psfc/eval/sector_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace psfc::eval {
namespace {

// Sectors are widened by this angle on both sides [rad]: far above the rounding of a ray's
// angle (heading + fixed offset, ~1e-15 rad), far below a sector.
constexpr double kSectorSlackRad = 1e-9;
// A blocker is shortened by this many margins at each end, so that a ray of the family that
// meets the shortened segment meets the real one robustly inside its endpoints.
constexpr double kBlockerShrinkMargins = 1e3;
// The automatic cell side: the first of 0.25 m · 1.1^k that fits the budget.
constexpr double kSmallestCellM = 0.25;
constexpr double kCellGrowth = 1.1;
// The per-cell block index is bounded too, whatever the budget.
constexpr double kMaxCells = 1 << 22;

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

std::array<Vec2, 4> corners_of(const Box& b) {
  return {Vec2{b.x_lo, b.y_lo}, Vec2{b.x_hi, b.y_lo}, Vec2{b.x_lo, b.y_hi}, Vec2{b.x_hi, b.y_hi}};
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
  for (const Vec2 corner : corners_of(b)) d = std::min(d, point_segment_distance(corner, seg));
  return d;
}

// The reach of rays from a box into one sector: box ⊕ triangle {0, R'·u0, R'·u1}, as the
// intersection of slabs over its five edge directions; and the sector's two edge directions.
struct SectorReach {
  std::array<double, 5> nx, ny;          // axes: x, y, normals of u0 and u1, the bisector
  std::array<double, 5> tri_lo, tri_hi;  // the triangle's projection on each axis [m]
  std::array<Vec2, 2> edges;             // u0, u1: the widened sector's edge directions
};

double cross(Vec2 u, Vec2 v) { return u.x_m * v.y_m - u.y_m * v.x_m; }

// Sectors (as an unwrapped range first..last) holding a direction from some point of the box
// to some point of the segment, which does not meet the box: the box and the segment lie on
// either side of a line, so these directions span less than a half turn, and the extreme ones
// are among the eight (endpoint − corner) vectors. Found by cross products; two atan2 calls.
void sector_span(const Box& box, const Segment& seg, double sector_rad, int& first, int& last) {
  std::array<Vec2, 8> v;
  std::size_t n = 0;
  for (const Vec2 end : {seg.a, seg.b}) {
    for (const Vec2 c : corners_of(box)) v[n++] = {end.x_m - c.x_m, end.y_m - c.y_m};
  }
  Vec2 lo = v[0], hi = v[0];  // most clockwise, most counter-clockwise
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (cross(lo, v[k]) < 0.0) lo = v[k];
    if (cross(hi, v[k]) > 0.0) hi = v[k];
  }
  const double a_lo = std::atan2(lo.y_m, lo.x_m);
  double a_hi = std::atan2(hi.y_m, hi.x_m);
  if (a_hi < a_lo) a_hi += 2.0 * std::numbers::pi;
  // The slack covers the rounding of the cross products and atan2 (~1e-15 rad) as well as the
  // rays' own angle rounding.
  first = static_cast<int>(std::floor((a_lo - kSectorSlackRad) / sector_rad));
  last = static_cast<int>(std::floor((a_hi + kSectorSlackRad) / sector_rad));
}

// Largest distance at which every ray of the family (origin in the box, direction between the
// sector's edges) hits the segment, or +inf when that is not guaranteed. `inner` is the segment
// shortened by a margin at each end. For one direction, the origins whose ray hits a segment
// form a convex set; from one origin, the directions form an arc; so the corners and edges
// decide for the whole family, and the distance along a direction to the segment's line is
// largest at a corner and at an edge direction.
double blocking_distance(const Box& box, const Segment& inner, const std::array<Vec2, 2>& edges) {
  double farthest = 0.0;
  for (const Vec2 d : edges) {
    for (const Vec2 c : corners_of(box)) {
      const double t = ray_segment_t(c.x_m, c.y_m, d.x_m, d.y_m, inner);
      if (t == kNoHit) return kNoHit;
      farthest = std::max(farthest, t);
    }
  }
  return farthest;
}

// Rounded down to a whole number of units, clamped to what a bound can hold.
std::uint16_t quantised_at_most(double value_m, double unit_m) {
  const double q = std::floor(value_m / unit_m);
  if (!(q > 0.0)) return 0;
  return q >= 65534.0 ? std::uint16_t{65534} : static_cast<std::uint16_t>(q);
}

// Square metres within `range_m` of some segment, over-estimated: each segment's bounding box
// grown by the range, summed, capped at the grid's area.
double reach_area_m2(std::span<const Segment> segments, double range_m, double grid_area_m2) {
  double sum = 0.0;
  for (const Segment& s : segments) {
    sum += (std::fabs(s.b.x_m - s.a.x_m) + 2.0 * range_m) * (std::fabs(s.b.y_m - s.a.y_m) + 2.0 * range_m);
    if (sum >= grid_area_m2) return grid_area_m2;
  }
  return sum;
}

// Cells within `range_m` of some segment at cell side h, over-estimated like reach_area_m2.
double reach_cells(std::span<const Segment> segments, double range_m, double h, double total_cells) {
  double sum = 0.0;
  for (const Segment& s : segments) {
    sum += (std::floor((std::fabs(s.b.x_m - s.a.x_m) + 2.0 * range_m) / h) + 2.0) *
           (std::floor((std::fabs(s.b.y_m - s.a.y_m) + 2.0 * range_m) / h) + 2.0);
    if (sum >= total_cells) return total_cells;
  }
  return sum;
}

}  // namespace

SectorTable::SectorTable(std::span<const Segment> segments, const RaycastGrid& grid, SectorTableOptions options)
    : options_(options) {
  if (!(options.range_m > 0.0) || !std::isfinite(options.range_m) || !(options.cell_size_m >= 0.0) ||
      !std::isfinite(options.cell_size_m) || options.sector_count < 3 || options.list_length < 2 ||
      options.max_segments_per_cell < 1) {
    throw std::invalid_argument(
        "SectorTable: range_m must be positive and finite, cell_size_m finite and >= 0 (0 = automatic), "
        "sector_count >= 3, list_length >= 2, max_segments_per_cell >= 1");
  }
  if (segments.size() > kMaxSegments) {
    throw std::invalid_argument("SectorTable: at most " + std::to_string(kMaxSegments) + " segments, got " +
                                std::to_string(segments.size()));
  }
  const int sector_count = options.sector_count;
  sectors_per_rad_ = sector_count / (2.0 * std::numbers::pi);
  if (!options.enabled || segments.empty() || grid.columns() == 0) return;

  const double margin = grid.margin_m();
  // The cells cover the segments' bounding box (from the grid's padded corner), not the whole
  // grid, whose last column and row may reach up to a grid cell beyond it.
  double x_hi = -kNoHit, y_hi = -kNoHit;
  for (const Segment& s : segments) x_hi = std::max({x_hi, s.a.x_m, s.b.x_m}), y_hi = std::max({y_hi, s.a.y_m, s.b.y_m});
  const double width_m = x_hi + 4.0 * margin - grid.origin().x_m, height_m = y_hi + 4.0 * margin - grid.origin().y_m;
  stride_ = static_cast<std::size_t>(options.list_length) + 1;
  const std::size_t block = static_cast<std::size_t>(sector_count) * stride_;
  const double block_bytes = static_cast<double>(block * sizeof(Candidate));

  // The cell side: as given, or the smallest step from 0.25 m whose estimated size fits.
  double h = options.cell_size_m;
  if (h == 0.0) {
    const double budget = std::max({static_cast<double>(options.memory_budget_bytes),
                                    static_cast<double>(options.budget_bytes_per_m2) *
                                        reach_area_m2(segments, options.range_m, width_m * height_m),
                                    static_cast<double>(options.budget_bytes_per_segment) * static_cast<double>(segments.size())});
    h = kSmallestCellM;
    for (;;) {
      const double cells = std::ceil(width_m / h) * std::ceil(height_m / h);
      const double bytes = cells * sizeof(std::uint32_t) + reach_cells(segments, options.range_m, h, cells) * block_bytes;
      if (cells <= kMaxCells && bytes <= budget) break;
      h *= kCellGrowth;
    }
  }
  h = std::max(h, std::sqrt(width_m * height_m / kMaxCells));
  cell_size_m_ = h;
  x0_m_ = grid.origin().x_m;
  y0_m_ = grid.origin().y_m;
  inv_cell_size_ = 1.0 / h;
  columns_ = std::max(1, static_cast<int>(std::ceil(width_m / h)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height_m / h)));

  segments_.assign(segments.begin(), segments.end());
  end_ = static_cast<std::uint16_t>(segments_.size());
  // Sentinels: ray_segment_t on NaN endpoints gives NaN, which fails `t <= max_range`.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  segments_.push_back({{nan, nan}, {nan, nan}});
  segments_.push_back({{nan, nan}, {nan, nan}});
  // A bound's unit: the smallest power of two that keeps range_m + 1 m within 16 bits.
  bound_unit_m_ = std::exp2(std::ceil(std::log2((options.range_m + 1.0) / 65534.0)));
  const auto truncated_uint16 = static_cast<std::uint16_t>(end_ + 1);

  const double sector_rad = 2.0 * std::numbers::pi / sector_count;
  const double reach_m = (options.range_m + margin) / std::cos(0.5 * sector_rad + kSectorSlackRad);
  std::vector<SectorReach> reach(static_cast<std::size_t>(sector_count));
  for (int m = 0; m < sector_count; ++m) {
    const double a0 = m * sector_rad - kSectorSlackRad, a1 = (m + 1) * sector_rad + kSectorSlackRad;
    const double u0x = std::cos(a0), u0y = std::sin(a0), u1x = std::cos(a1), u1y = std::sin(a1);
    SectorReach& r = reach[static_cast<std::size_t>(m)];
    r.nx = {1.0, 0.0, -u0y, -u1y, std::cos(0.5 * (a0 + a1))};
    r.ny = {0.0, 1.0, u0x, u1x, std::sin(0.5 * (a0 + a1))};
    r.edges = {Vec2{u0x, u0y}, Vec2{u1x, u1y}};
    for (std::size_t k = 0; k < 5; ++k) {
      const double p0 = reach_m * (u0x * r.nx[k] + u0y * r.ny[k]);
      const double p1 = reach_m * (u1x * r.nx[k] + u1y * r.ny[k]);
      r.tri_lo[k] = std::min({0.0, p0, p1});
      r.tri_hi[k] = std::max({0.0, p0, p1});
    }
  }

  // Block 0: complete empty lists (no segment within range). Block 1: lists that send every
  // ray to the DDA from t = 0 (a cell with too many segments within range).
  constexpr std::uint32_t kEmptyBlock = 0;
  const auto dda_block = static_cast<std::uint32_t>(block);
  lists_.assign(2 * block, Candidate{65535, end_});
  for (std::size_t k = 0; k < static_cast<std::size_t>(sector_count); ++k) lists_[block + k * stride_] = {0, truncated_uint16};
  const std::size_t cell_count = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cell_block_.assign(cell_count, kEmptyBlock);

  struct Found {
    double bound_m;
    std::uint32_t segment;
  };
  std::vector<std::vector<Found>> found(static_cast<std::size_t>(sector_count));
  std::vector<double> blocked_beyond(static_cast<std::size_t>(sector_count));
  std::vector<std::uint32_t> seen(end_, 0);  // the cell that last gathered the segment, + 1
  std::vector<std::uint32_t> near;
  std::size_t truncated = 0, tabulated_lists = 0;
  const double gather_m = options.range_m + 2.0 * margin;
  // Entries per grid cell, summed over rectangles (a summed-area table): a cell far from every
  // segment is recognised without visiting the grid cells around it.
  const auto grid_columns = static_cast<std::size_t>(grid.columns());
  std::vector<std::uint32_t> entries_below(grid_columns + 1, 0);  // row 0 of the table: zeros
  entries_below.resize((grid_columns + 1) * (static_cast<std::size_t>(grid.rows()) + 1), 0);
  for (int gr = 0; gr < grid.rows(); ++gr) {
    std::uint32_t in_row = 0;
    for (int gc = 0; gc < grid.columns(); ++gc) {
      in_row += static_cast<std::uint32_t>(grid.cell(gc, gr).size());
      const std::size_t at = (static_cast<std::size_t>(gr) + 1) * (grid_columns + 1) + static_cast<std::size_t>(gc) + 1;
      entries_below[at] = entries_below[at - (grid_columns + 1)] + in_row;
    }
  }
  auto entries_in = [&](int c_lo, int c_hi, int r_lo, int r_hi) {
    auto at = [&](int c, int r) { return entries_below[static_cast<std::size_t>(r) * (grid_columns + 1) + static_cast<std::size_t>(c)]; };
    return at(c_hi + 1, r_hi + 1) - at(c_lo, r_hi + 1) - at(c_hi + 1, r_lo) + at(c_lo, r_lo);
  };

  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < columns_; ++col) {
      const std::size_t cell = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(col);
      const Box box{x0_m_ + col * h - margin, y0_m_ + row * h - margin, x0_m_ + (col + 1) * h + margin,
                    y0_m_ + (row + 1) * h + margin};
      // The segments of the grid cells within range of the box (a superset of those in range).
      near.clear();
      bool crowded = false;
      const int c_lo = grid.column_of(box.x_lo - gather_m), c_hi = grid.column_of(box.x_hi + gather_m);
      const int r_lo = grid.row_of(box.y_lo - gather_m), r_hi = grid.row_of(box.y_hi + gather_m);
      if (entries_in(c_lo, c_hi, r_lo, r_hi) == 0) continue;  // the shared empty block
      for (int gr = r_lo; gr <= r_hi && !crowded; ++gr) {
        for (int gc = c_lo; gc <= c_hi && !crowded; ++gc) {
          for (const RaycastGrid::Entry& e : grid.cell(gc, gr)) {
            if (seen[e.index] == cell + 1) continue;
            seen[e.index] = static_cast<std::uint32_t>(cell + 1);
            if (box_segment_distance(box, e.wall) > options.range_m + margin) continue;
            near.push_back(e.index);
            if (near.size() > static_cast<std::size_t>(options.max_segments_per_cell)) {
              crowded = true;
              break;
            }
          }
        }
      }
      if (crowded) {
        cell_block_[cell] = dda_block;
        continue;
      }
      if (near.empty()) continue;  // the shared empty block
      std::sort(near.begin(), near.end());

      for (auto& f : found) f.clear();
      std::fill(blocked_beyond.begin(), blocked_beyond.end(), kNoHit);
      for (const std::uint32_t i : near) {
        const Segment& seg = segments_[i];
        const double distance = box_segment_distance(box, seg);
        int first = 0, last = sector_count - 1;
        if (distance > margin) {
          sector_span(box, seg, sector_rad, first, last);
          if (last - first + 1 >= sector_count) first = 0, last = sector_count - 1;
        }
        const double ex = seg.b.x_m - seg.a.x_m, ey = seg.b.y_m - seg.a.y_m;
        const double length = std::hypot(ex, ey);
        const double shrink = kBlockerShrinkMargins * margin;
        const bool may_block = distance > margin && length > 4.0 * shrink;
        const Segment inner = may_block ? Segment{{seg.a.x_m + ex / length * shrink, seg.a.y_m + ey / length * shrink},
                                                  {seg.b.x_m - ex / length * shrink, seg.b.y_m - ey / length * shrink}}
                                        : seg;
        for (int s = first; s <= last; ++s) {
          const int m = ((s % sector_count) + sector_count) % sector_count;
          const SectorReach& r = reach[static_cast<std::size_t>(m)];
          // Clip the segment to box ⊕ triangle; what remains is where a ray of this family can
          // hit it, and its distance from the box bounds every such hit from below.
          double s_lo = 0.0, s_hi = 1.0;
          bool inside = true;
          for (std::size_t k = 0; k < 5 && inside; ++k) {
            double box_lo = kNoHit, box_hi = -kNoHit;
            for (const Vec2 c : corners_of(box)) {
              const double p = c.x_m * r.nx[k] + c.y_m * r.ny[k];
              box_lo = std::min(box_lo, p);
              box_hi = std::max(box_hi, p);
            }
            inside = clip_to_slab(seg, r.nx[k], r.ny[k], box_lo + r.tri_lo[k] - margin, box_hi + r.tri_hi[k] + margin,
                                  s_lo, s_hi);
          }
          if (!inside) continue;
          const double bound = box_segment_distance(box, sub_segment(seg, s_lo, s_hi)) - margin;
          found[static_cast<std::size_t>(m)].push_back({bound, i});
          if (may_block) {
            // + 2 margins: the rounding of every ray's own t stays far below one.
            const double u = blocking_distance(box, inner, r.edges) + 2.0 * margin;
            double& b = blocked_beyond[static_cast<std::size_t>(m)];
            b = std::min(b, u);
          }
        }
      }

      const auto offset = static_cast<std::uint32_t>(lists_.size());
      lists_.resize(lists_.size() + block, Candidate{65535, end_});
      cell_block_[cell] = offset;
      ++tabulated_cells_;
      for (int m = 0; m < sector_count; ++m) {
        std::vector<Found>& f = found[static_cast<std::size_t>(m)];
        // Behind a blocker: a bound beyond it means a hit beyond it, never first, never tied.
        const double beyond = blocked_beyond[static_cast<std::size_t>(m)];
        std::erase_if(f, [&](const Found& x) { return x.bound_m > beyond; });
        std::sort(f.begin(), f.end(), [](const Found& x, const Found& y) {
          return x.bound_m < y.bound_m || (x.bound_m == y.bound_m && x.segment < y.segment);
        });
        ++tabulated_lists;
        Candidate* list = lists_.data() + offset + static_cast<std::size_t>(m) * stride_;
        const std::size_t kept = std::min(f.size(), stride_ - 1);
        for (std::size_t k = 0; k < kept; ++k) {
          list[k] = {quantised_at_most(f[k].bound_m, bound_unit_m_), static_cast<std::uint16_t>(f[k].segment)};
        }
        if (f.size() > kept) {
          list[stride_ - 1] = {quantised_at_most(f[kept].bound_m, bound_unit_m_), truncated_uint16};
          ++truncated;
        }
      }
    }
  }
  lists_.shrink_to_fit();
  truncated_fraction_ = tabulated_lists == 0 ? 0.0 : static_cast<double>(truncated) / static_cast<double>(tabulated_lists);
}

RayHit SectorTable::cast(const RaycastGrid& grid, Vec2 origin, Vec2 dir, double angle_rad,
                         double max_range_m) const noexcept {
  if (lists_.empty() || !(max_range_m <= options_.range_m)) return grid.cast(origin, dir, max_range_m);
  const double sx = (origin.x_m - x0_m_) * inv_cell_size_;
  const double sy = (origin.y_m - y0_m_) * inv_cell_size_;
  if (!(sx >= 0.0 && sx < columns_ && sy >= 0.0 && sy < rows_)) return grid.cast(origin, dir, max_range_m);
  const std::size_t cell = static_cast<std::size_t>(static_cast<int>(sy)) * static_cast<std::size_t>(columns_) +
                           static_cast<std::size_t>(static_cast<int>(sx));
  const Candidate* c = lists_.data() + cell_block_[cell] + static_cast<std::size_t>(sector_of(angle_rad)) * stride_;
  RayHit best;
  auto take = [&](RayHit hit) {
    const bool better = (hit.t_m < best.t_m) | ((hit.t_m == best.t_m) & (hit.segment < best.segment));
    if (better && hit.segment >= 0) best = hit;
  };
  for (std::size_t k = 0; k < stride_; ++k) {
    // Every later candidate's bound is at least this one's: none can beat or tie the best.
    if (bound_m(c[k]) > best.t_m) return best;
    if (c[k].segment >= end_) {
      // A truncated list: the DDA decides among the rest, all hit at or beyond this bound.
      if (c[k].segment != end_) take(grid.cast(origin, dir, max_range_m, bound_m(c[k]), best.t_m));
      return best;
    }
    const double t = ray_segment_t(origin.x_m, origin.y_m, dir.x_m, dir.y_m, segments_[c[k].segment]);
    if (t <= max_range_m) take({t, static_cast<int>(c[k].segment)});
  }
  return best;
}

}  // namespace psfc::eval
