// The sector table (the sonar sweep's fast path) must give exactly the brute-force answer, on
// the same adversarial rays as the grid, and the sweep through it must equal the DDA sweep.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "psfc/eval/field_geometry.hpp"
#include "psfc/eval/sector_table.hpp"
#include "psfc/eval/sonar.hpp"
#include "test_fields.hpp"

using namespace psfc::eval;
using psfc::eval::test::Rng;

namespace {

std::vector<std::vector<Segment>> fields_under_test(Rng& rng) {
  std::vector<std::vector<Segment>> fields;
  fields.push_back(test::office_walls(rng, 46));
  fields.push_back(test::office_walls(rng, 396));
  fields.push_back(test::random_segments(rng, 46));
  fields.push_back(test::random_segments(rng, 396, 10.0, 1.5));
  auto border = test::border_walls(rng, 30);
  auto office = test::office_walls(rng, 20);
  border.insert(border.end(), office.begin(), office.end());
  fields.push_back(border);
  return fields;
}

Vec2 normalized(Vec2 v) {
  const double n = std::hypot(v.x_m, v.y_m);
  return {v.x_m / n, v.y_m / n};
}

}  // namespace

TEST_CASE("sector table cast equals brute force bit for bit on 100k rays", "[sector_table]") {
  Rng rng(2024);
  int rays = 0, hits = 0, mismatches = 0;
  std::string first;
  for (const auto& walls : fields_under_test(rng)) {
    // Short lists truncate often (the DDA then starts at the first bound left out); large
    // cells hold many candidates; the automatic cell side is what rollouts use.
    for (const auto& [list_length, cell_size_m] : {std::pair{2, 0.0}, std::pair{4, 0.0}, std::pair{6, 0.25}, std::pair{3, 0.9}}) {
      SectorTableOptions options;
      options.list_length = list_length;
      options.cell_size_m = cell_size_m;
      const FieldGeometry field = make_field_geometry(10.0, 10.0, walls, {}, {}, options);
      REQUIRE_FALSE(field.sonar_table.empty());
      for (int i = 0; i < 5000; ++i) {
        const Segment& s = field.segments[static_cast<std::size_t>(rng.below(static_cast<int>(field.segments.size())))];
        Vec2 origin{rng.uniform(0.0, 10.0), rng.uniform(0.0, 10.0)};
        double angle = rng.uniform(-std::numbers::pi, std::numbers::pi);
        switch (i % 5) {
          case 1: {  // just off a wall
            const double u = rng.uniform(), off = std::pow(10.0, rng.uniform(-12.0, -2.0)) * (rng.below(2) ? 1 : -1);
            const Vec2 e = normalized({s.b.x_m - s.a.x_m, s.b.y_m - s.a.y_m});
            origin = {s.a.x_m + u * (s.b.x_m - s.a.x_m) - off * e.y_m, s.a.y_m + u * (s.b.y_m - s.a.y_m) + off * e.x_m};
            break;
          }
          case 2:  // along a wall
            origin = s.a;
            angle = std::atan2(s.b.y_m - s.a.y_m, s.b.x_m - s.a.x_m);
            break;
          case 3: {  // at an endpoint
            const Vec2 p = rng.below(2) ? s.a : s.b;
            angle = std::atan2(p.y_m - origin.y_m, p.x_m - origin.x_m);
            break;
          }
          case 4: {  // along a sector boundary (multiples of 7.5°) from a table-cell corner
            const double h = field.sonar_table.cell_size_m();
            const int cells = static_cast<int>(10.0 / h) + 1;
            origin = {field.grid.origin().x_m + h * rng.below(cells), field.grid.origin().y_m + h * rng.below(cells)};
            angle = rng.below(48) * (2.0 * std::numbers::pi / 48.0);
            break;
          }
          default: break;
        }
        const Vec2 dir{std::cos(angle), std::sin(angle)};
        const double range = rng.below(3) == 0 ? rng.uniform(0.0, 5.0) : 5.0;
        const RayHit table = field.sonar_table.cast(field.grid, origin, dir, angle, range);
        const RayHit brute = ray_cast_brute_force(field.segments, origin, dir, range);
        ++rays;
        hits += brute.segment >= 0;
        if (!(table.t_m == brute.t_m && table.segment == brute.segment) && mismatches++ == 0) {
          std::ostringstream out;
          out.precision(17);
          out << "kind " << i % 5 << " origin (" << origin.x_m << ", " << origin.y_m << ") angle " << angle
              << ": table " << table.t_m << " #" << table.segment << ", brute " << brute.t_m << " #" << brute.segment;
          first = out.str();
        }
      }
    }
  }
  INFO(hits << " of " << rays << " rays hit; " << first);
  CHECK(rays == 100000);
  CHECK(mismatches == 0);
  CHECK(hits > rays / 2);
  CHECK(hits < rays);
}

TEST_CASE("sonar sweep through the table equals the DDA sweep and the brute force", "[sector_table][sonar]") {
  Rng rng(77);
  const SonarRing ring(RobotParams{}, kAllSonars);
  for (const auto& walls : fields_under_test(rng)) {
    const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
    for (int i = 0; i < 1000; ++i) {
      const Pose pose{rng.uniform(0.2, 9.8), rng.uniform(0.2, 9.8), rng.uniform(-std::numbers::pi, std::numbers::pi)};
      const SonarReadings fast = ring.read(field, pose);
      REQUIRE(fast == ring.read(field.grid, pose));
      for (int k = 0; k < kSonarCount; k += 5) {
        double nearest = kNoHit;
        for (int j = 0; j < kBeamRayCount; ++j) {
          const SonarRay ray = ring.ray(pose, k, j);
          nearest = std::fmin(nearest, ray_cast_brute_force(field.segments, ray.origin, ray.dir, 5.0).t_m);
        }
        REQUIRE(fast[static_cast<std::size_t>(k)] == std::fmax(0.10, std::fmin(5.0, nearest)));
      }
    }
  }
}

TEST_CASE("sector table: beyond its range - outside its cells - or disabled - it defers to the grid", "[sector_table]") {
  const std::vector<Segment> walls = {{{8.0, 0.0}, {8.0, 10.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  // 7 m away: beyond the table's 5 m range, answered by the DDA.
  const RayHit far = field.sonar_table.cast(field.grid, {1.0, 5.0}, {1.0, 0.0}, 0.0, 9.0);
  CHECK(far.t_m == 7.0);
  CHECK(far.segment == 4);
  // From outside the field.
  const RayHit outside = field.sonar_table.cast(field.grid, {-3.0, 5.0}, {1.0, 0.0}, 0.0, 5.0);
  CHECK(outside.t_m == 3.0);
  CHECK(outside.segment == 3);
  SectorTableOptions off;
  off.enabled = false;
  const FieldGeometry plain = make_field_geometry(10.0, 10.0, walls, {}, {}, off);
  CHECK(plain.sonar_table.empty());
  CHECK(plain.sonar_table.cast(plain.grid, {5.0, 5.0}, {1.0, 0.0}, 0.0, 5.0).t_m == 3.0);
  SectorTableOptions bad;
  bad.list_length = 1;
  CHECK_THROWS_WITH(SectorTable(field.segments, field.grid, bad), Catch::Contains("list_length >= 2"));
}

TEST_CASE("sector table: sector_of wraps any angle onto 0..sector_count-1", "[sector_table]") {
  const FieldGeometry field = make_field_geometry(10.0, 10.0, {});
  const SectorTable& t = field.sonar_table;
  const double sector = 2.0 * std::numbers::pi / 48.0;
  CHECK(t.sector_of(0.0) == 0);
  CHECK(t.sector_of(0.5 * sector) == 0);
  CHECK(t.sector_of(1.5 * sector) == 1);
  CHECK(t.sector_of(-0.5 * sector) == 47);
  CHECK(t.sector_of(2.0 * std::numbers::pi + 2.5 * sector) == 2);
  CHECK(t.sector_of(-7.0 * 2.0 * std::numbers::pi + 3.5 * sector) == 3);
  CHECK(t.sector_of(1e6) >= 0);
  CHECK(t.sector_of(1e6) < 48);
}

namespace {

// Rays from anywhere in the field (a fifth of them along a wall, from its endpoint) must equal
// the brute force; returns the number of mismatches and describes the first.
int mismatches_on_random_rays(const FieldGeometry& field, double width_m, double height_m, Rng& rng, int rays,
                              std::string& first) {
  int mismatches = 0;
  for (int i = 0; i < rays; ++i) {
    Vec2 origin{rng.uniform(0.0, width_m), rng.uniform(0.0, height_m)};
    double angle = rng.uniform(-std::numbers::pi, std::numbers::pi);
    if (i % 5 == 0) {
      const Segment& s = field.segments[static_cast<std::size_t>(rng.below(static_cast<int>(field.segments.size())))];
      origin = s.a;
      angle = std::atan2(s.b.y_m - s.a.y_m, s.b.x_m - s.a.x_m);
    }
    const Vec2 dir{std::cos(angle), std::sin(angle)};
    const RayHit table = field.sonar_table.cast(field.grid, origin, dir, angle, 5.0);
    const RayHit brute = ray_cast_brute_force(field.segments, origin, dir, 5.0);
    if (!(table.t_m == brute.t_m && table.segment == brute.segment) && mismatches++ == 0) {
      std::ostringstream out;
      out.precision(17);
      out << "origin (" << origin.x_m << ", " << origin.y_m << ") angle " << angle << ": table " << table.t_m << " #"
          << table.segment << ", brute " << brute.t_m << " #" << brute.segment;
      first = out.str();
    }
  }
  return mismatches;
}

}  // namespace

TEST_CASE("sector table: cells out of every segment's range share one empty block and answer exactly", "[sector_table]") {
  // A 60 x 30 m hall with a few walls in one corner: most cells see nothing within 5 m.
  Rng rng(515);
  std::vector<Segment> walls;
  for (int i = 0; i < 20; ++i) {
    const double x = rng.uniform(2.0, 12.0), y = rng.uniform(2.0, 12.0);
    walls.push_back({{x, y}, {x + rng.uniform(-1.5, 1.5), y + rng.uniform(0.1, 1.5)}});
  }
  const FieldGeometry field = make_field_geometry(60.0, 30.0, walls);
  const SectorTable& table = field.sonar_table;
  const double h = table.cell_size_m();
  const auto cells = static_cast<std::size_t>(std::ceil(60.0 / h) * std::ceil(30.0 / h));
  INFO("cell " << h << " m, " << table.tabulated_cells() << " of about " << cells << " cells tabulated");
  // The middle of the hall (more than 5 m from every wall) holds no lists of its own.
  CHECK(table.tabulated_cells() < cells * 9 / 10);
  std::string first;
  CHECK(mismatches_on_random_rays(field, 60.0, 30.0, rng, 20000, first) == 0);
  INFO(first);
  // From the middle of the hall nothing is within 5 m.
  const RayHit none = table.cast(field.grid, {40.0, 15.0}, {1.0, 0.0}, 0.0, 5.0);
  CHECK(none.segment == -1);
  CHECK(none.t_m == kNoHit);
}

TEST_CASE("sector table: a cell with more segments in range than max_segments_per_cell goes to the DDA, exactly", "[sector_table]") {
  Rng rng(616);
  SectorTableOptions crowded;
  crowded.max_segments_per_cell = 12;
  const FieldGeometry field = make_field_geometry(10.0, 10.0, test::random_segments(rng, 96, 10.0, 1.5), {}, {}, crowded);
  const FieldGeometry roomy = make_field_geometry(10.0, 10.0, std::vector<Segment>(field.segments.begin() + 4, field.segments.end()));
  // Most cells see more than 12 of the 100 segments within 5 m: those go to the DDA.
  CHECK(field.sonar_table.tabulated_cells() < roomy.sonar_table.tabulated_cells());
  std::string first;
  CHECK(mismatches_on_random_rays(field, 10.0, 10.0, rng, 20000, first) == 0);
  INFO(first);
}

TEST_CASE("sector table: the automatic cell side keeps the table within its memory budget", "[sector_table]") {
  Rng rng(717);
  const SectorTableOptions defaults;
  for (const int segments : {10, 50, 100, 200, 400}) {
    const FieldGeometry field = make_field_geometry(10.0, 10.0, test::office_walls(rng, segments - 4));
    INFO(segments << " segments: table " << field.sonar_table.memory_bytes() << " bytes at " << field.sonar_table.cell_size_m() << " m");
    const std::size_t budget = std::max(defaults.memory_budget_bytes, defaults.budget_bytes_per_segment * field.segments.size());
    CHECK(field.sonar_table.memory_bytes() <= budget + 2 * sizeof(Segment));
    // The office of the paper and of the generated sets: the whole geometry under 1 MB up to
    // 200 segments.
    if (segments <= 200) CHECK(field.memory_bytes() < 1000000);
  }
  // A 1 km square of nothing but its outer walls: only the band along the walls is tabulated.
  const FieldGeometry hall = make_field_geometry(1000.0, 1000.0, {});
  CHECK(hall.memory_bytes() < 100000000);
  CHECK(hall.sonar_table.cast(hall.grid, {500.0, 500.0}, {1.0, 0.0}, 0.0, 5.0).segment == -1);
  CHECK(hall.sonar_table.cast(hall.grid, {997.0, 500.0}, {1.0, 0.0}, 0.0, 5.0).t_m == 3.0);
}
