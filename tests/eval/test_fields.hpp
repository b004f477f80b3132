// Deterministic test and benchmark fields for the simulator's geometry. Random numbers come
// from splitmix64 counters, so every platform builds the same fields.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "psfc/eval/field_geometry.hpp"
#include "psfc/eval/noise.hpp"

namespace psfc::eval::test {

/// A tiny reproducible uniform generator.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  double uniform() { return unit_uniform(splitmix64(state_++)); }                   // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }       // [lo, hi)
  int below(int n) { return static_cast<int>(uniform() * n); }                       // 0..n-1
  // A grid-aligned coordinate: a multiple of `step` in [0, extent].
  double snapped(double extent, double step) { return step * below(static_cast<int>(extent / step) + 1); }

 private:
  std::uint64_t state_;
};

/// `count` random segments in the square [0, size]², lengths up to max_length_m; every third one
/// has both endpoints snapped to multiples of 0.25 m (cell boundaries and corners of a 0.5 m grid).
inline std::vector<Segment> random_segments(Rng& rng, int count, double size_m = 10.0,
                                            double max_length_m = 3.0) {
  std::vector<Segment> walls;
  for (int i = 0; i < count; ++i) {
    if (i % 3 == 0) {
      const double x = rng.snapped(size_m, 0.25), y = rng.snapped(size_m, 0.25);
      double x2 = x + 0.25 * (rng.below(9) - 4), y2 = y + 0.25 * (rng.below(9) - 4);
      if (x2 == x && y2 == y) x2 += 0.25;
      walls.push_back({{x, y}, {std::fmin(size_m, std::fmax(0.0, x2)), std::fmin(size_m, std::fmax(0.0, y2))}});
    } else {
      const double x = rng.uniform(0.0, size_m), y = rng.uniform(0.0, size_m);
      const double angle = rng.uniform(0.0, 6.283185307179586), length = rng.uniform(0.01, max_length_m);
      walls.push_back({{x, y},
                       {std::fmin(size_m, std::fmax(0.0, x + length * std::cos(angle))),
                        std::fmin(size_m, std::fmax(0.0, y + length * std::sin(angle)))}});
    }
  }
  return walls;
}

/// An office-like layout: axis-aligned wall pieces on a 0.25 m lattice (so many lie exactly on
/// cell boundaries), `count` in all, lengths 0.5..3 m, clipped to the field.
inline std::vector<Segment> office_walls(Rng& rng, int count, double size_m = 10.0) {
  std::vector<Segment> walls;
  for (int i = 0; i < count; ++i) {
    const double x = rng.snapped(size_m, 0.25), y = rng.snapped(size_m, 0.25);
    const double length = 0.25 * (2 + rng.below(11));
    if (rng.below(2) == 0) {
      walls.push_back({{x, y}, {std::fmin(size_m, x + length), y}});
    } else {
      walls.push_back({{x, y}, {x, std::fmin(size_m, y + length)}});
    }
    if (walls.back().a.x_m == walls.back().b.x_m && walls.back().a.y_m == walls.back().b.y_m) {
      walls.back().b.x_m = x - length;  // clipped to a point at the far border: extend the other way
    }
  }
  return walls;
}

/// Extra walls lying on the field border itself (on top of the outer walls) and touching it.
inline std::vector<Segment> border_walls(Rng& rng, int count, double size_m = 10.0) {
  std::vector<Segment> walls;
  for (int i = 0; i < count; ++i) {
    const double u = rng.uniform(0.0, size_m - 1.0), length = rng.uniform(0.2, 1.0);
    switch (i % 6) {
      case 0: walls.push_back({{u, 0.0}, {u + length, 0.0}}); break;                   // on the bottom border
      case 1: walls.push_back({{size_m, u}, {size_m, u + length}}); break;             // on the right border
      case 2: walls.push_back({{u, size_m}, {u + length, size_m}}); break;             // on the top border
      case 3: walls.push_back({{0.0, u}, {0.0, u + length}}); break;                   // on the left border
      case 4: walls.push_back({{u, 0.0}, {u + length * 0.5, length}}); break;          // touching the bottom
      default: walls.push_back({{size_m, u}, {size_m - length, u + length}}); break;   // touching the right
    }
  }
  return walls;
}

}  // namespace psfc::eval::test
