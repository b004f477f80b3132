// Internal to the generator: the counter-based draws, the layout a family builds (walls,
// obstacles, start, targets) with the distance queries the families place things by, and the
// builder of each family. Not installed.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "psfc/eval/generator.hpp"
#include "psfc/eval/geometry.hpp"
#include "psfc/eval/kinematics.hpp"
#include "psfc/eval/noise.hpp"

namespace psfc::eval::generator_detail {

inline constexpr double kPi = std::numbers::pi;
/// Narrower than this between two things is a slot no robot passes (inflated diameter 0.5 m plus
/// room to steer) and no office has: families keep gaps either 0 (flush) or at least this.
inline constexpr double kSlotM = 0.6;

/// Uniform numbers from splitmix64 of (seed, family, index, attempt, n) for n = 0, 1, 2, ...
class Draws {
 public:
  Draws(std::uint64_t seed, Family family, std::uint64_t index, std::uint64_t attempt) noexcept {
    key_ = splitmix64(seed);
    key_ = splitmix64(key_ ^ static_cast<std::uint64_t>(family));
    key_ = splitmix64(key_ ^ index);
    key_ = splitmix64(key_ ^ attempt);
  }
  /// [0, 1)
  double uniform() noexcept { return unit_uniform(splitmix64(key_ ^ splitmix64(counter_++))); }
  /// [lo, hi)
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  /// lo .. hi, both included
  int integer(int lo, int hi) noexcept {
    const int n = hi - lo + 1;
    const int k = static_cast<int>(uniform() * n);
    return lo + (k < n ? k : n - 1);
  }
  bool chance(double p) noexcept { return uniform() < p; }

 private:
  std::uint64_t key_ = 0;
  std::uint64_t counter_ = 0;
};

/// sqrt(dx² + dy²): std::hypot need not round the same on every libm, sqrt must.
inline double euclid(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

/// round(v · per_m) / per_m: the double nearest the decimal, so files read "3.45".
inline double snap(double v, double per_m) { return std::round(v * per_m) / per_m + 0.0; }
inline double snap_wall(double v) { return snap(v, 20.0); }    ///< 0.05 m
inline double snap_point(double v) { return snap(v, 100.0); }  ///< 0.01 m
inline double snap_fine(double v) { return snap(v, 1000.0); }  ///< 0.001 m
/// A heading rounded to 0.001 rad, inside (−π, π].
inline double snap_heading(double h) {
  const double s = snap(wrap_angle(h), 1000.0);
  return s > kPi ? 3.141 : (s <= -kPi ? -3.141 : s);
}

/// A length for a description: "1.5", "0.85" (up to 3 decimals, no trailing zeros).
[[nodiscard]] std::string decimal(double v);

/// "1 box", "3 boxes".
[[nodiscard]] std::string counted(std::size_t n, const char* one, const char* many);

/// An axis-aligned rectangle, x0 < x1, y0 < y1 [m].
struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  [[nodiscard]] double width() const noexcept { return x1 - x0; }
  [[nodiscard]] double height() const noexcept { return y1 - y0; }
  [[nodiscard]] std::vector<Vec2> polygon() const { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
  [[nodiscard]] bool contains(Vec2 p) const noexcept { return p.x_m >= x0 && p.x_m <= x1 && p.y_m >= y0 && p.y_m <= y1; }
};

/// Distance between two closed segments (0 when they meet).
[[nodiscard]] double segment_distance(const Segment& a, const Segment& b);
/// Distance between a closed polygon (its area included) and a segment (0 when they meet).
[[nodiscard]] double polygon_segment_distance(const std::vector<Vec2>& polygon, const Segment& s);
/// Gap between two boxes (0 when they touch or overlap).
[[nodiscard]] double box_gap(const Box& a, const Box& b);
/// Furniture either touches (flush, desks side by side) or leaves a gap of at least kSlotM, and
/// never overlaps: does `b` do so with every one of `boxes`?
[[nodiscard]] bool fits_among(const Box& b, const std::vector<Box>& boxes);
/// Inside or on a convex polygon (every obstacle the generator makes is convex).
[[nodiscard]] bool inside_convex_polygon(const std::vector<Vec2>& polygon, Vec2 p);

/// What a family builds; the driver turns it into a Field.
struct Layout {
  Layout() = default;
  explicit Layout(const GeneratorOptions& o) : width_m(o.width_m), height_m(o.height_m) {}

  double width_m = 10.0;
  double height_m = 10.0;
  std::vector<Segment> walls;
  std::vector<std::vector<Vec2>> obstacles;
  Pose start;
  std::vector<Vec2> targets;
  std::string summary;  ///< what was drawn, for the description ("3 inner walls, 7 boxes")

  [[nodiscard]] std::vector<Segment> outer_walls() const;
  /// Distance from p to the nearest outer wall, wall or obstacle edge; 0 inside an obstacle.
  [[nodiscard]] double clearance_at(Vec2 p) const;
  [[nodiscard]] bool inside(Vec2 p, double margin_m = 0.0) const noexcept {
    return p.x_m >= margin_m && p.x_m <= width_m - margin_m && p.y_m >= margin_m && p.y_m <= height_m - margin_m;
  }
  /// A point with clearance_at >= clearance_m inside `region`, uniform, or nullopt after `tries`.
  [[nodiscard]] std::optional<Vec2> free_point(Draws& d, double clearance_m, const Box& region, int tries = 200) const;
  /// A point just beyond clearance_m (up to 0.3 m more) from a random inner wall or obstacle edge
  /// (or, one time in four, an outer wall), clear of everything else, inside `region` when given;
  /// nullopt after `tries`.
  [[nodiscard]] std::optional<Vec2> point_beside_something(Draws& d, double clearance_m, int tries = 60,
                                                           const Box* region = nullptr) const;
};

/// A frame for layouts drawn "upright" (start at the bottom, heading +y) and then turned by a
/// quarter turn and optionally a small angle about the field's centre.
struct Frame {
  Frame(const GeneratorOptions& o, int quarter_turns, double extra_turn_rad)
      : quarter(quarter_turns), extra_rad(extra_turn_rad), field_w_m(o.width_m), field_h_m(o.height_m) {}
  int quarter = 0;         ///< 0..3 quarter turns counter-clockwise
  double extra_rad = 0.0;  ///< further turn [rad]; 0 keeps the mapping exact
  double field_w_m = 10.0, field_h_m = 10.0;
  /// The upright layout's extent: the field's, swapped for odd quarters.
  [[nodiscard]] double local_w_m() const noexcept { return quarter % 2 ? field_h_m : field_w_m; }
  [[nodiscard]] double local_h_m() const noexcept { return quarter % 2 ? field_w_m : field_h_m; }
  /// Field coordinates of an upright point, rounded to 1 mm (0.01 m when turned by extra_rad).
  [[nodiscard]] Vec2 to_field(Vec2 local) const;
  [[nodiscard]] std::vector<Vec2> to_field(const std::vector<Vec2>& polygon) const;
  /// Field heading of an upright heading [rad].
  [[nodiscard]] double heading(double local_rad) const noexcept { return local_rad + quarter * kPi / 2.0 + extra_rad; }
};

/// Furniture: a desk, a cabinet, a table or a crate, long side along x, not yet placed [m].
struct Furniture {
  double long_m = 1.0;
  double deep_m = 0.6;
};
[[nodiscard]] Furniture draw_furniture(Draws& d);

// One builder per family; nullopt when the draw leaves no room (the driver draws again).
[[nodiscard]] std::optional<Layout> build_office(const GeneratorOptions& o, Draws& d, bool tour);
[[nodiscard]] std::optional<Layout> build_corridor(const GeneratorOptions& o, Draws& d);
[[nodiscard]] std::optional<Layout> build_rooms(const GeneratorOptions& o, Draws& d);
[[nodiscard]] std::optional<Layout> build_u_trap(const GeneratorOptions& o, Draws& d);
[[nodiscard]] std::optional<Layout> build_pillars(const GeneratorOptions& o, Draws& d);

}  // namespace psfc::eval::generator_detail
