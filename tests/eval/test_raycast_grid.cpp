// The grid's nearest hit must equal the brute force over all segments to the last bit
// (SPEC §2 / issue 4), on random rays and on the rays that break careless grids: from near and on
// walls, along walls, through segment endpoints and through cell corners, on fields whose walls
// lie on the border.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "psfc/eval/field_geometry.hpp"
#include "psfc/eval/geometry.hpp"
#include "psfc/eval/raycast_grid.hpp"
#include "test_fields.hpp"

using namespace psfc::eval;
using psfc::eval::test::Rng;

namespace {

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
Vec2 normalized(Vec2 v) {
  const double n = std::hypot(v.x_m, v.y_m);
  return n > 0.0 ? Vec2{v.x_m / n, v.y_m / n} : Vec2{1.0, 0.0};
}

struct Ray {
  Vec2 origin;
  Vec2 dir;
  double range_m;
};

// One ray of a mix of kinds; `lattice_m` is the spacing of the cell corners to aim at.
Ray make_ray(Rng& rng, const FieldGeometry& field, double lattice_m, int kind) {
  const auto& segs = field.segments;
  const Segment& s = segs[static_cast<std::size_t>(rng.below(static_cast<int>(segs.size())))];
  const Vec2 e{s.b.x_m - s.a.x_m, s.b.y_m - s.a.y_m};
  const Vec2 eu = normalized(e);
  const double ranges[] = {5.0, 20.0, 1e9, rng.uniform(0.0, 6.0)};
  const double range = ranges[rng.below(4)];
  auto random_point = [&] { return Vec2{rng.uniform(-0.5, field.width_m + 0.5), rng.uniform(-0.5, field.height_m + 0.5)}; };
  switch (kind) {
    case 0:  // anywhere, including outside the field
      return {random_point(), unit(rng.uniform(0.0, 6.3)), range};
    case 1: {  // just off a wall, either side, 1e-12 .. 1e-2 m away
      const double u = rng.uniform();
      const double off = std::pow(10.0, rng.uniform(-12.0, -2.0)) * (rng.below(2) ? 1.0 : -1.0);
      const Vec2 o{s.a.x_m + u * e.x_m - off * eu.y_m, s.a.y_m + u * e.y_m + off * eu.x_m};
      return {o, unit(rng.uniform(0.0, 6.3)), range};
    }
    case 2: {  // along a wall: from its line (before, on or past it), in either direction
      const double u = rng.uniform(-1.0, 2.0);
      const Vec2 o{s.a.x_m + u * e.x_m, s.a.y_m + u * e.y_m};
      const Vec2 d = rng.below(2) ? eu : Vec2{-eu.x_m, -eu.y_m};
      return {rng.below(4) == 0 ? s.a : o, d, range};
    }
    case 3: {  // aimed exactly at an endpoint
      const Vec2 o = random_point();
      const Vec2 p = rng.below(2) ? s.a : s.b;
      return {o, normalized({p.x_m - o.x_m, p.y_m - o.y_m}), range};
    }
    case 4: {  // through a cell corner (or from one)
      const Vec2 corner{field.grid.origin().x_m + lattice_m * rng.below(static_cast<int>(field.width_m / lattice_m) + 2),
                        field.grid.origin().y_m + lattice_m * rng.below(static_cast<int>(field.height_m / lattice_m) + 2)};
      if (rng.below(3) == 0) return {corner, unit(rng.uniform(0.0, 6.3)), range};
      const Vec2 o = random_point();
      return {o, normalized({corner.x_m - o.x_m, corner.y_m - o.y_m}), range};
    }
    default: {  // from an endpoint or a 0.25 m lattice point, axis-aligned or random direction
      const Vec2 o = rng.below(2) ? (rng.below(2) ? s.a : s.b)
                                  : Vec2{rng.snapped(field.width_m, 0.25), rng.snapped(field.height_m, 0.25)};
      const Vec2 axis[] = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}};
      return {o, rng.below(2) ? axis[rng.below(4)] : unit(rng.uniform(0.0, 6.3)), range};
    }
  }
}

struct Tally {
  int rays = 0;
  int hits = 0;
  int mismatches = 0;
  std::string first_mismatch;
};

void compare(const FieldGeometry& field, Rng& rng, int ray_count, double lattice_m, Tally& tally) {
  for (int i = 0; i < ray_count; ++i) {
    const Ray ray = make_ray(rng, field, lattice_m, i % 6);
    const RayHit grid = field.grid.cast(ray.origin, ray.dir, ray.range_m);
    const RayHit brute = ray_cast_brute_force(field.segments, ray.origin, ray.dir, ray.range_m);
    ++tally.rays;
    if (brute.segment >= 0) ++tally.hits;
    if (!(grid.t_m == brute.t_m && grid.segment == brute.segment)) {
      if (tally.mismatches++ == 0) {
        std::ostringstream out;
        out.precision(17);
        out << "ray " << i << " kind " << i % 6 << " origin (" << ray.origin.x_m << ", " << ray.origin.y_m
            << ") dir (" << ray.dir.x_m << ", " << ray.dir.y_m << ") range " << ray.range_m << ": grid t "
            << grid.t_m << " seg " << grid.segment << ", brute t " << brute.t_m << " seg " << brute.segment;
        tally.first_mismatch = out.str();
      }
    }
  }
}

struct NamedField {
  std::string name;
  std::vector<Segment> walls;
};

std::vector<NamedField> test_fields() {
  Rng rng(20261212);
  std::vector<NamedField> fields;
  fields.push_back({"random 50", test::random_segments(rng, 46)});
  fields.push_back({"random 400", test::random_segments(rng, 396)});
  fields.push_back({"office 50", test::office_walls(rng, 46)});
  fields.push_back({"office 400", test::office_walls(rng, 396)});
  {
    auto walls = test::office_walls(rng, 26);
    const auto border = test::border_walls(rng, 20);
    walls.insert(walls.end(), border.begin(), border.end());
    fields.push_back({"office + border walls 50", walls});
  }
  {
    auto walls = test::random_segments(rng, 300);
    const auto border = test::border_walls(rng, 96);
    walls.insert(walls.end(), border.begin(), border.end());
    fields.push_back({"random + border walls 400", walls});
  }
  return fields;
}

}  // namespace

TEST_CASE("grid cast equals brute force bit for bit on 120k rays (automatic cells)", "[grid]") {
  Rng rng(7);
  for (const NamedField& f : test_fields()) {
    const FieldGeometry field = make_field_geometry(10.0, 10.0, f.walls);
    Tally tally;
    compare(field, rng, 20000, field.grid.cell_size_m(), tally);
    INFO(f.name << ": " << field.segments.size() << " segments, cell " << field.grid.cell_size_m()
                << " m, " << tally.hits << " of " << tally.rays << " rays hit; " << tally.first_mismatch);
    CHECK(tally.mismatches == 0);
    // The mix must exercise both outcomes, or the comparison proves little.
    CHECK(tally.hits > tally.rays / 2);
    CHECK(tally.hits < tally.rays);
  }
}

TEST_CASE("grid cast equals brute force for other cell sizes - 0.25 m lattice aligned or not", "[grid]") {
  Rng rng(11);
  for (const double cell_m : {0.25, 0.5, 0.37, 1.0, 3.3}) {
    for (const NamedField& f : test_fields()) {
      const FieldGeometry field = make_field_geometry(10.0, 10.0, f.walls, {}, GridOptions{cell_m});
      REQUIRE(field.grid.cell_size_m() == cell_m);
      Tally tally;
      compare(field, rng, 4000, cell_m, tally);
      INFO(f.name << " cell " << cell_m << ": " << tally.first_mismatch);
      CHECK(tally.mismatches == 0);
    }
  }
}

TEST_CASE("grid bounds enclose every segment - border walls included", "[grid]") {
  const std::vector<Segment> walls = {{{0.0, 2.0}, {0.0, 3.0}}, {{10.0, 10.0}, {7.0, 10.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  const RaycastGrid& g = field.grid;
  CHECK(g.origin().x_m < 0.0);
  CHECK(g.origin().y_m < 0.0);
  CHECK(g.origin().x_m + g.columns() * g.cell_size_m() > 10.0);
  CHECK(g.origin().y_m + g.rows() * g.cell_size_m() > 10.0);
  // A ray from inside straight at the left border hits it at exactly 1 m; the wall lying on the
  // outer wall ties with it and the lower index (the outer wall, 3) wins, as in the brute force.
  const RayHit hit = g.cast({1.0, 2.5}, {-1.0, 0.0}, 5.0);
  CHECK(hit.t_m == 1.0);
  CHECK(hit.segment == 3);
  // Along the top border, from outside the field: the collinear rule gives the nearest point.
  const RayHit along = g.cast({12.0, 10.0}, {-1.0, 0.0}, 5.0);
  CHECK(along.t_m == 2.0);
  CHECK(along.segment == 1);  // (10,0)-(10,10) is hit at its endpoint (10,10) at t = 2 too
}

TEST_CASE("supercover: a segment through a cell corner is in all four cells and found from each", "[grid]") {
  // Cell 1 m, grid origin just below 0, so lattice corners sit at ~integers.
  const std::vector<Segment> walls = {{{2.5, 2.5}, {3.5, 3.5}}};  // passes exactly through (3, 3)
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls, {}, GridOptions{1.0});
  const RaycastGrid& g = field.grid;
  const int c = g.column_of(3.0 - 0.5), r = g.row_of(3.0 - 0.5);
  auto holds = [&](int col, int row) {
    for (const RaycastGrid::Entry& e : g.cell(col, row)) if (e.index == 4) return true;
    return false;
  };
  CHECK(holds(c, r));
  CHECK(holds(c + 1, r + 1));
  CHECK(holds(c + 1, r));  // touches only at the corner
  CHECK(holds(c, r + 1));
  // Rays that live only in the corner-adjacent cells hit it exactly at the corner.
  const RayHit from_right = g.cast({3.5, 2.5}, normalized({-0.5, 0.5}), 5.0);
  CHECK(from_right.segment == 4);
  CHECK(from_right.t_m == ray_segment_t({3.5, 2.5}, normalized({-0.5, 0.5}), field.segments[4]));
  CHECK(from_right.t_m == Approx(std::sqrt(0.5)).epsilon(1e-14));
  const RayHit from_left = g.cast({2.5, 3.5}, normalized({0.5, -0.5}), 5.0);
  CHECK(from_left.segment == 4);
  CHECK(from_left.t_m == Approx(std::sqrt(0.5)).epsilon(1e-14));
}

TEST_CASE("tiny segments are found - inside a cell and straddling a boundary", "[grid]") {
  // The grid's column boundaries depend only on the outer walls, so find one first.
  const double boundary_x = make_field_geometry(10.0, 10.0, {}, {}, GridOptions{0.5}).grid.origin().x_m + 10 * 0.5;
  const std::vector<Segment> walls = {{{4.2, 4.2}, {4.2 + 1e-7, 4.2}},  // inside a cell
                                      {{boundary_x - 1e-9, 6.0}, {boundary_x + 1e-9, 6.0 + 1e-9}}};  // across it
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls, {}, GridOptions{0.5});
  REQUIRE(field.grid.column_of(walls[1].a.x_m) + 1 == field.grid.column_of(walls[1].b.x_m));
  for (const Segment& s : {walls[0], walls[1]}) {
    const Vec2 mid{0.5 * (s.a.x_m + s.b.x_m), 0.5 * (s.a.y_m + s.b.y_m)};
    for (const Vec2 from : {Vec2{1.0, 1.0}, Vec2{9.0, 1.3}, Vec2{5.0, 9.0}, Vec2{0.3, 6.0}}) {
      const Vec2 dir = normalized({mid.x_m - from.x_m, mid.y_m - from.y_m});
      const RayHit grid = field.grid.cast(from, dir, 20.0);
      const RayHit brute = ray_cast_brute_force(field.segments, from, dir, 20.0);
      CHECK(grid.segment >= 4);
      CHECK(grid.t_m == brute.t_m);
      CHECK(grid.segment == brute.segment);
    }
  }
}

TEST_CASE("max range: hits beyond it are misses - a hit exactly at it counts", "[grid]") {
  const std::vector<Segment> walls = {{{5.0, 0.0}, {5.0, 10.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  CHECK(field.grid.cast({2.0, 5.0}, {1.0, 0.0}, 3.0).t_m == 3.0);
  CHECK(field.grid.cast({2.0, 5.0}, {1.0, 0.0}, 2.5).segment == -1);
  CHECK(field.grid.cast({2.0, 5.0}, {1.0, 0.0}, 2.5).t_m == kNoHit);
}

TEST_CASE("grid: a cast resumed from t with a known best completes the caller's search exactly", "[grid]") {
  // The sector table's fallback: the caller has tested every segment hit before from_t and
  // holds the best of those; the grid's partial cast plus that best is the brute-force answer.
  Rng rng(9091);
  int rays = 0, mismatches = 0;
  for (const auto& walls : {test::office_walls(rng, 96), test::random_segments(rng, 196, 10.0, 1.5)}) {
    std::vector<Segment> segments = walls;
    const RaycastGrid grid(segments);
    for (int i = 0; i < 20000; ++i) {
      const Vec2 origin{rng.uniform(0.0, 10.0), rng.uniform(0.0, 10.0)};
      const double angle = rng.uniform(-std::numbers::pi, std::numbers::pi);
      const Vec2 dir{std::cos(angle), std::sin(angle)};
      const double from_t = rng.below(4) == 0 ? 0.0 : rng.uniform(0.0, 6.0);
      // What the caller found: the best over the segments hit before from_t.
      RayHit caller;
      for (std::size_t k = 0; k < segments.size(); ++k) {
        const double t = ray_segment_t(origin, dir, segments[k]);
        if (t < from_t && t <= 5.0 && (t < caller.t_m || (t == caller.t_m && static_cast<int>(k) < caller.segment))) {
          caller = {t, static_cast<int>(k)};
        }
      }
      const RayHit rest = grid.cast(origin, dir, 5.0, from_t, caller.t_m);
      RayHit combined = caller;
      if (rest.segment >= 0 && (rest.t_m < combined.t_m || (rest.t_m == combined.t_m && rest.segment < combined.segment))) combined = rest;
      const RayHit brute = ray_cast_brute_force(segments, origin, dir, 5.0);
      ++rays;
      mismatches += !(combined.t_m == brute.t_m && combined.segment == brute.segment);
    }
  }
  CHECK(rays == 40000);
  CHECK(mismatches == 0);
}
