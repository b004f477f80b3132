// The sector table (the sonar sweep's fast path) must give exactly the brute-force answer, on
// the same adversarial rays as the grid, and the sweep through it must equal the DDA sweep.
#include <catch2/catch.hpp>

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
    for (const int list_length : {2, 6}) {
      SectorTableOptions options;
      options.list_length = list_length;
      const FieldGeometry field = make_field_geometry(10.0, 10.0, walls, {}, {}, options);
      REQUIRE_FALSE(field.sonar_table.empty());
      for (int i = 0; i < 10000; ++i) {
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
          case 4:  // along a sector boundary (multiples of 7.5°) from a table-cell corner
            origin = {0.25 * rng.below(41), 0.25 * rng.below(41)};
            angle = rng.below(48) * (2.0 * std::numbers::pi / 48.0);
            break;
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
