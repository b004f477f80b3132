#include "psfc/eval/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace psfc::eval {

namespace {

constexpr double kSqrt2 = 1.4142135623730951;

// std::hypot need not round the same on every libm; sqrt must (the plan is the same bits everywhere).
double euclid(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

// Among equal f the deeper cell (smaller h) first: on open floor every cell of the
// parallelogram between start and target ties, and this expands a line of them, not the area.
struct OpenEntry {
  double f;
  double h;
  std::size_t k;
  bool operator>(const OpenEntry& o) const noexcept {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return k > o.k;
  }
};

// The arrays of a plan, kept per thread from one plan to the next: allocating them afresh costs
// more (page faults) than the search itself on a 10 × 10 m field. Released after a plan of a
// field over kKeepCells cells.
struct Workspace {
  static constexpr std::size_t kKeepCells = std::size_t{1} << 20;
  std::vector<std::uint8_t> blocked;
  std::vector<double> g;                // cost from the leg's start [m]
  std::vector<std::uint32_t> parent;    // Search::kNone for a source (cells fit: kMaxPlannerCells < 2^32)
  std::vector<std::uint32_t> state;     // see Search::reached
  std::vector<OpenEntry> open;          // a binary heap, smallest first
  std::uint32_t generation = 0;
  void release() { *this = Workspace{}; }
};

class Grid {
 public:
  Grid(double width_m, double height_m, double cell_m, std::vector<std::uint8_t>& blocked)
      : cell_m_(cell_m),
        nx_(std::max(1, static_cast<int>(std::ceil(width_m / cell_m)))),
        ny_(std::max(1, static_cast<int>(std::ceil(height_m / cell_m)))),
        blocked_(blocked) {
    blocked_.assign(cells(), 0);
  }
  std::size_t cells() const noexcept { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }

  int nx() const noexcept { return nx_; }
  int ny() const noexcept { return ny_; }
  double cell_m() const noexcept { return cell_m_; }
  std::size_t index(int i, int j) const noexcept { return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i); }
  Vec2 centre(int i, int j) const noexcept { return {(i + 0.5) * cell_m_, (j + 0.5) * cell_m_}; }
  Vec2 centre(std::size_t k) const noexcept { return centre(static_cast<int>(k % static_cast<std::size_t>(nx_)), static_cast<int>(k / static_cast<std::size_t>(nx_))); }
  bool blocked(std::size_t k) const noexcept { return blocked_[k] != 0; }
  bool blocked(int i, int j) const noexcept { return blocked_[index(i, j)] != 0; }
  void block(int i, int j) noexcept { blocked_[index(i, j)] = 1; }
  int column_of(double x_m) const noexcept { return std::clamp(static_cast<int>(std::floor(x_m / cell_m_)), 0, nx_ - 1); }
  int row_of(double y_m) const noexcept { return std::clamp(static_cast<int>(std::floor(y_m / cell_m_)), 0, ny_ - 1); }

  // Calls visit(i, j) for every cell whose centre is within radius_m of the segment (closed),
  // row by row, until visit returns false; returns false then. The x-range of a row comes from
  // the segment's bounding box widened by the radius, cut down to the part of the row within the
  // radius of the segment's supporting strip; the exact distance test decides each cell.
  template <class Visit>
  bool for_each_cell_near(const Segment& s, double radius_m, Visit&& visit) const {
    const double r_sq = radius_m * radius_m;
    const double ex = s.b.x_m - s.a.x_m, ey = s.b.y_m - s.a.y_m;
    const double length = std::sqrt(ex * ex + ey * ey);
    const double lo_y = std::min(s.a.y_m, s.b.y_m) - radius_m, hi_y = std::max(s.a.y_m, s.b.y_m) + radius_m;
    const double lo_x = std::min(s.a.x_m, s.b.x_m) - radius_m, hi_x = std::max(s.a.x_m, s.b.x_m) + radius_m;
    const int j0 = std::max(0, static_cast<int>(std::floor(lo_y / cell_m_ - 0.5)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::ceil(hi_y / cell_m_ - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      const double yc = (j + 0.5) * cell_m_;
      double x_from = lo_x, x_to = hi_x;
      // Within the radius of the segment's line: |cross(e, p − a)| <= radius·length, where
      // cross(e, p − a) = c − ey·x on this row.
      if (length > 0.0 && ey != 0.0) {
        const double c = ex * (yc - s.a.y_m) + ey * s.a.x_m;
        const double x1 = (c - radius_m * length) / ey, x2 = (c + radius_m * length) / ey;
        x_from = std::max(x_from, std::min(x1, x2));
        x_to = std::min(x_to, std::max(x1, x2));
      }
      const int i0 = std::max(0, static_cast<int>(std::floor(x_from / cell_m_ - 0.5)) - 1);
      const int i1 = std::min(nx_ - 1, static_cast<int>(std::ceil(x_to / cell_m_ - 0.5)) + 1);
      for (int i = i0; i <= i1; ++i) {
        if (point_segment_distance_sq((i + 0.5) * cell_m_, yc, s) <= r_sq && !visit(i, j)) return false;
      }
    }
    return true;
  }

 private:
  double cell_m_;
  int nx_, ny_;
  std::vector<std::uint8_t>& blocked_;
};

// Every cell whose centre is within h of the segment is free: then every point of the segment
// is within h of a free centre (the cell containing it has one).
bool line_of_sight(const Grid& grid, Vec2 a, Vec2 b, double h_m) {
  return grid.for_each_cell_near({a, b}, h_m, [&](int i, int j) { return !grid.blocked(i, j); });
}

struct LegPlan {
  bool reached = false;
  bool start_blocked = false;
  std::vector<Vec2> path;  // start point, shortened, to the end point
};

class Search {
 public:
  Search(const Grid& grid, Workspace& w) : grid_(grid), g_(w.g), parent_(w.parent), state_(w.state), open_(w.open), generation_(w.generation) {
    // New cells are 0, below every generation's stamps; old ones are below the next generation's.
    if (g_.size() < grid.cells()) {
      g_.resize(grid.cells());
      parent_.resize(grid.cells());
      state_.resize(grid.cells(), 0);
    }
  }

  LegPlan plan(Vec2 from, Vec2 target, double target_radius_m, double h_m) {
    if (generation_ >= (std::uint32_t{1} << 31) - 2) {
      std::fill(state_.begin(), state_.end(), 0);
      generation_ = 0;
    }
    ++generation_;
    open_.clear();
    LegPlan leg;
    const double cell = grid_.cell_m();
    const int ti = grid_.column_of(target.x_m), tj = grid_.row_of(target.y_m);
    const bool target_cell_free = !grid_.blocked(ti, tj);
    auto is_goal = [&](std::size_t k) {
      if (target_cell_free) return k == grid_.index(ti, tj);
      const Vec2 c = grid_.centre(k);
      const double dx = c.x_m - target.x_m, dy = c.y_m - target.y_m;
      return dx * dx + dy * dy < target_radius_m * target_radius_m;
    };
    // Admissible with several goal cells: a goal centre is within target_radius + h of the
    // target's cell centre, and the octile distance is at most 1.0824 times the Euclidean one.
    const double slack_cells = target_cell_free ? 0.0 : 1.1 * (target_radius_m + h_m) / cell;
    auto heuristic = [&](std::size_t k) {
      const int i = static_cast<int>(k % static_cast<std::size_t>(grid_.nx()));
      const int j = static_cast<int>(k / static_cast<std::size_t>(grid_.nx()));
      const double dx = std::abs(i - ti), dy = std::abs(j - tj);
      const double octile = std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
      return std::max(0.0, octile - slack_cells) * cell;
    };

    // Sources: the start's cell, or (a start nearer a wall than R) the free cells within two
    // cells of it, each entered at its straight-line distance.
    const int si = grid_.column_of(from.x_m), sj = grid_.row_of(from.y_m);
    auto seed = [&](int i, int j) {
      const std::size_t k = grid_.index(i, j);
      const Vec2 c = grid_.centre(i, j);
      const double g = euclid(c.x_m - from.x_m, c.y_m - from.y_m);
      if (reached(k) && g_[k] <= g) return;
      state_[k] = 2 * generation_;
      g_[k] = g;
      parent_[k] = kNone;
      push({g + heuristic(k), heuristic(k), k});
    };
    if (!grid_.blocked(si, sj)) {
      seed(si, sj);
    } else {
      for (int j = std::max(0, sj - 2); j <= std::min(grid_.ny() - 1, sj + 2); ++j) {
        for (int i = std::max(0, si - 2); i <= std::min(grid_.nx() - 1, si + 2); ++i) {
          if (!grid_.blocked(i, j)) seed(i, j);
        }
      }
      if (open_.empty()) {
        leg.start_blocked = true;
        return leg;
      }
    }

    std::size_t goal = kNoCell;
    while (!open_.empty()) {
      std::pop_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
      const std::size_t k = open_.back().k;
      open_.pop_back();
      if (closed(k)) continue;
      close(k);
      if (is_goal(k)) {
        goal = k;
        break;
      }
      const int i = static_cast<int>(k % static_cast<std::size_t>(grid_.nx()));
      const int j = static_cast<int>(k / static_cast<std::size_t>(grid_.nx()));
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if (di == 0 && dj == 0) continue;
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= grid_.nx() || nj >= grid_.ny()) continue;
          const std::size_t n = grid_.index(ni, nj);
          if (grid_.blocked(n) || closed(n)) continue;
          const double g = g_[k] + ((di != 0 && dj != 0) ? kSqrt2 * cell : cell);
          if (reached(n) && g_[n] <= g) continue;
          state_[n] = 2 * generation_;
          g_[n] = g;
          parent_[n] = static_cast<std::uint32_t>(k);
          const double h = heuristic(n);
          push({g + h, h, n});
        }
      }
    }
    if (goal == kNoCell) return leg;

    std::vector<Vec2> raw;
    for (std::uint32_t k = static_cast<std::uint32_t>(goal); k != kNone; k = parent_[k]) raw.push_back(grid_.centre(k));
    raw.push_back(from);
    std::reverse(raw.begin(), raw.end());
    if (target_cell_free) raw.push_back(target);
    leg.reached = true;
    leg.path = shorten(raw, h_m);
    return leg;
  }

 private:
  static constexpr std::size_t kNoCell = std::numeric_limits<std::size_t>::max();
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  void push(const OpenEntry& e) {
    open_.push_back(e);
    std::push_heap(open_.begin(), open_.end(), std::greater<OpenEntry>());
  }

  // A cell's state is stamped with the leg's generation g (2g reached, 2g + 1 closed, less:
  // not yet seen by this leg), so a new leg needs no clearing of the arrays.
  bool reached(std::size_t k) const noexcept { return state_[k] >= 2 * generation_; }
  bool closed(std::size_t k) const noexcept { return state_[k] == 2 * generation_ + 1; }
  void close(std::size_t k) noexcept { state_[k] = 2 * generation_ + 1; }

  // From each kept point, the farthest later point in sight (greedy string pulling), then the
  // bends pulled tight.
  std::vector<Vec2> shorten(const std::vector<Vec2>& raw, double h_m) const {
    std::vector<Vec2> out = {raw.front()};
    std::size_t anchor = 0;
    while (anchor + 1 < raw.size()) {
      std::size_t next = anchor + 1;
      for (std::size_t k = raw.size() - 1; k > anchor + 1; --k) {
        if (line_of_sight(grid_, raw[anchor], raw[k], h_m)) {
          next = k;
          break;
        }
      }
      out.push_back(raw[next]);
      anchor = next;
    }
    tighten(out, h_m);
    return out;
  }

  // String pulling keeps the grid path's bends, which may lie well past the corner the path
  // turns round (a grid path takes its diagonal steps first or last). Each bend v between a and
  // b slides back along v→a as far as b stays in sight, then along v→b as far as a does (the
  // farthest sighted point by bisection; v itself always is), which walks it toward the corner;
  // a bend from which b is in sight of a goes. Every segment kept has been checked in sight.
  void tighten(std::vector<Vec2>& path, double h_m) const {
    auto lerp = [](Vec2 p, Vec2 q, double t) { return Vec2{p.x_m + t * (q.x_m - p.x_m), p.y_m + t * (q.y_m - p.y_m)}; };
    auto slide = [&](Vec2 v, Vec2 toward, Vec2 other) {
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < 12; ++k) {
        const double mid = (lo + hi) / 2.0;
        if (line_of_sight(grid_, lerp(v, toward, mid), other, h_m)) lo = mid;
        else hi = mid;
      }
      return lerp(v, toward, lo);
    };
    for (int pass = 0; pass < 4; ++pass) {
      double moved_m = 0.0;
      for (std::size_t i = 1; i + 1 < path.size(); ++i) {
        const Vec2 a = path[i - 1], b = path[i + 1];
        if (line_of_sight(grid_, a, b, h_m)) {
          path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
          --i;
          moved_m = kNoHit;
          continue;
        }
        const Vec2 before = path[i];
        path[i] = slide(slide(path[i], a, b), b, a);
        moved_m = std::max(moved_m, euclid(path[i].x_m - before.x_m, path[i].y_m - before.y_m));
      }
      if (moved_m < 0.01) break;
    }
  }

  const Grid& grid_;
  std::vector<double>& g_;
  std::vector<std::uint32_t>& parent_;
  std::vector<std::uint32_t>& state_;
  std::vector<OpenEntry>& open_;
  std::uint32_t& generation_;
};

double path_length_m(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += euclid(path[i].x_m - path[i - 1].x_m, path[i].y_m - path[i - 1].y_m);
  return length;
}

void check_options(const PlannerOptions& o) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("planner: " + what); };
  if (!(o.cell_m > 0.0) || !std::isfinite(o.cell_m)) bad("cell_m must be a positive number of metres, got " + std::to_string(o.cell_m));
  if (!(o.margin_m >= 0.0) || !std::isfinite(o.margin_m)) bad("margin_m must be >= 0 m, got " + std::to_string(o.margin_m));
  if (!(o.robot_radius_m > 0.0) || !std::isfinite(o.robot_radius_m)) bad("robot_radius_m must be > 0 m, got " + std::to_string(o.robot_radius_m));
  if (!(o.target_radius_m > 0.0) || !std::isfinite(o.target_radius_m)) bad("target_radius_m must be > 0 m, got " + std::to_string(o.target_radius_m));
}

}  // namespace

std::vector<Segment> field_segments(const Field& field) {
  const double w = field.width_m, h = field.height_m;
  std::vector<Segment> segments = {{{0.0, 0.0}, {w, 0.0}}, {{w, 0.0}, {w, h}}, {{w, h}, {0.0, h}}, {{0.0, h}, {0.0, 0.0}}};
  segments.insert(segments.end(), field.walls.begin(), field.walls.end());
  for (const auto& polygon : field.obstacles) {
    const auto edges = polygon_segments(polygon);
    segments.insert(segments.end(), edges.begin(), edges.end());
  }
  return segments;
}

double PlanResult::longest_leg_m() const noexcept {
  double longest = 0.0;
  for (const double l : leg_length_m) longest = std::max(longest, l);
  return longest;
}

PlanResult plan_route(const Field& field, const PlannerOptions& options) {
  check_options(options);
  PlanResult result;
  const double area_m2 = field.width_m * field.height_m;
  result.cell_m = std::max(options.cell_m, std::sqrt(area_m2 / static_cast<double>(kMaxPlannerCells)));
  // Rounding of the cell count may exceed the cap by a row and a column; grow the cell until not.
  while (std::ceil(field.width_m / result.cell_m) * std::ceil(field.height_m / result.cell_m) > static_cast<double>(kMaxPlannerCells)) {
    result.cell_m *= 1.001;
  }
  const double h_m = result.cell_m * kSqrt2 / 2.0;
  result.inflation_m = options.robot_radius_m + std::max(options.margin_m, h_m);

  thread_local Workspace workspace;
  Grid grid(field.width_m, field.height_m, result.cell_m, workspace.blocked);
  struct ReleaseLarge {
    Workspace& w;
    std::size_t cells;
    ~ReleaseLarge() {
      if (cells > Workspace::kKeepCells) w.release();
    }
  } release_large{workspace, grid.cells()};
  for (const Segment& s : field_segments(field)) {
    grid.for_each_cell_near(s, result.inflation_m, [&](int i, int j) {
      grid.block(i, j);
      return true;
    });
  }

  // A line of sight is widened a hair beyond h so that a centre at exactly h counts as near.
  const double sight_m = h_m * (1.0 + 1e-9) + 1e-12;
  Search search(grid, workspace);
  Vec2 from{field.start.x_m, field.start.y_m};
  for (std::size_t t = 0; t < field.targets.size(); ++t) {
    LegPlan leg = search.plan(from, field.targets[t], options.target_radius_m, sight_m);
    if (!leg.reached) {
      result.failed_leg = static_cast<int>(t);
      result.start_blocked = leg.start_blocked;
      return result;
    }
    const double length = path_length_m(leg.path);
    result.leg_length_m.push_back(length);
    result.total_length_m += length;
    from = leg.path.back();
    if (options.keep_paths) result.leg_paths.push_back(std::move(leg.path));
  }
  result.solvable = true;
  return result;
}

double time_limit_for_leg_s(double planned_leg_m, double v_max_mps) {
  if (!(v_max_mps > 0.0)) throw std::invalid_argument("time_limit_for_leg_s: v_max_mps must be > 0, got " + std::to_string(v_max_mps));
  return std::ceil(kTimeLimitBaseS + kTimeLimitSlowdown * planned_leg_m / v_max_mps);
}

}  // namespace psfc::eval
