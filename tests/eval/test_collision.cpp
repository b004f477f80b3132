// Disc/segment overlap (SPEC §2 collision): touching counts, the segment's ends are respected,
// and the grid query equals the brute force.
#include <catch2/catch.hpp>

#include <vector>

#include "psfc/eval/collision.hpp"
#include "psfc/eval/field_geometry.hpp"
#include "test_fields.hpp"

using namespace psfc::eval;

TEST_CASE("collision: a disc near a wall - touching - overlapping or clear", "[collision]") {
  const std::vector<Segment> walls = {{{3.0, 5.0}, {4.0, 5.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  CHECK_FALSE(disc_overlaps_any(field.grid, {3.5, 5.21}, 0.2));
  CHECK(disc_overlaps_any(field.grid, {3.5, 5.19}, 0.2));
  CHECK(disc_overlaps_any(field.grid, {3.5, 4.81}, 0.2));  // from the other side
  CHECK(disc_overlaps_any(field.grid, {3.5, 5.0}, 0.2));   // centre on the wall
  // Exactly touching (distance == radius, both exact in binary) counts as contact.
  CHECK(disc_overlaps_any(field.grid, {3.5, 5.25}, 0.25));
  CHECK_FALSE(disc_overlaps_any(field.grid, {3.5, 5.25}, std::nextafter(0.25, 0.0)));
  // The outer walls are there: touching the left border.
  CHECK(disc_overlaps_any(field.grid, {0.25, 2.0}, 0.25));
  CHECK_FALSE(disc_overlaps_any(field.grid, {0.3, 2.0}, 0.25));
}

TEST_CASE("collision: beyond a segment's end only the endpoint counts", "[collision]") {
  const std::vector<Segment> walls = {{{3.0, 5.0}, {4.0, 5.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  // 0.15 m off the wall's line but past its end: the endpoint (4, 5) is 0.212 m away.
  CHECK_FALSE(disc_overlaps_any(field.grid, {4.15, 5.15}, 0.2));
  CHECK(disc_overlaps_any(field.grid, {4.1, 5.1}, 0.2));   // 0.141 m from the endpoint
  CHECK(disc_overlaps_any(field.grid, {4.19, 5.0}, 0.2));  // on the line, 0.19 m past the end
  CHECK_FALSE(disc_overlaps_any(field.grid, {4.21, 5.0}, 0.2));
  CHECK(disc_overlaps_any(field.grid, {2.85, 4.85}, 0.22));  // past the other end, 0.212 m
  CHECK_FALSE(disc_overlaps_any(field.grid, {2.85, 4.85}, 0.21));
}

TEST_CASE("collision: a corner between two walls", "[collision]") {
  const std::vector<Segment> walls = {{{5.0, 5.0}, {5.0, 7.0}}, {{5.0, 5.0}, {7.0, 5.0}}};
  const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
  CHECK(disc_overlaps_any(field.grid, {5.1, 5.1}, 0.2));          // inside the corner
  CHECK_FALSE(disc_overlaps_any(field.grid, {5.3, 5.3}, 0.2));    // inside, clear of both
  CHECK_FALSE(disc_overlaps_any(field.grid, {4.85, 4.85}, 0.2));  // outside, 0.212 from the vertex
  CHECK(disc_overlaps_any(field.grid, {4.9, 4.9}, 0.2));          // outside, 0.141 from the vertex
}

TEST_CASE("collision: the grid query equals the brute force on 100k random discs", "[collision]") {
  test::Rng rng(31);
  for (const int count : {46, 396}) {
    auto walls = test::office_walls(rng, count / 2);
    const auto random = test::random_segments(rng, count - count / 2);
    walls.insert(walls.end(), random.begin(), random.end());
    const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);
    int overlaps = 0, mismatches = 0;
    for (int i = 0; i < 50000; ++i) {
      const Vec2 c{rng.uniform(-0.3, 10.3), rng.uniform(-0.3, 10.3)};
      const double radius = rng.uniform(0.01, 0.6);
      const bool grid = disc_overlaps_any(field.grid, c, radius);
      overlaps += grid;
      mismatches += grid != disc_overlaps_any_brute_force(field.segments, c, radius);
    }
    INFO(count << " walls: " << overlaps << " overlaps of 50000");
    CHECK(mismatches == 0);
    CHECK(overlaps > 5000);
    CHECK(overlaps < 45000);
  }
}
