// The reference intersection and distance functions on hand-made cases with known answers.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "psfc/eval/geometry.hpp"

using namespace psfc::eval;

TEST_CASE("ray/segment: a perpendicular hit gives the distance along the ray", "[geometry]") {
  const Segment wall{{3.0, -1.0}, {3.0, 1.0}};
  CHECK(ray_segment_t({1.0, 0.0}, {1.0, 0.0}, wall) == 2.0);
  CHECK(ray_segment_t({1.0, 0.5}, {1.0, 0.0}, wall) == 2.0);
  // 45 degrees: t = 2 * sqrt(2) up to rounding of the direction.
  const double h = std::sqrt(0.5);
  CHECK(ray_segment_t({1.0, -1.0}, {h, h}, wall) == Approx(2.0 * std::sqrt(2.0)).epsilon(1e-15));
}

TEST_CASE("ray/segment: misses behind - beside and pointing away", "[geometry]") {
  const Segment wall{{3.0, -1.0}, {3.0, 1.0}};
  CHECK(ray_segment_t({4.0, 0.0}, {1.0, 0.0}, wall) == kNoHit);   // wall behind the origin
  CHECK(ray_segment_t({1.0, 0.0}, {-1.0, 0.0}, wall) == kNoHit);  // pointing away
  CHECK(ray_segment_t({1.0, 1.5}, {1.0, 0.0}, wall) == kNoHit);   // passes above the end
}

TEST_CASE("ray/segment: endpoints are part of the segment", "[geometry]") {
  const Segment wall{{3.0, -1.0}, {3.0, 1.0}};
  CHECK(ray_segment_t({1.0, 1.0}, {1.0, 0.0}, wall) == 2.0);
  CHECK(ray_segment_t({1.0, -1.0}, {1.0, 0.0}, wall) == 2.0);
  CHECK(ray_segment_t({1.0, std::nextafter(1.0, 2.0)}, {1.0, 0.0}, wall) == kNoHit);
  // Origin on the segment: t = 0.
  CHECK(ray_segment_t({3.0, 0.25}, {1.0, 0.0}, wall) == 0.0);
  CHECK(ray_segment_t({3.0, 0.25}, {-1.0, 0.0}, wall) == 0.0);
}

TEST_CASE("ray/segment: parallel misses - collinear hits the nearest point ahead", "[geometry]") {
  const Segment wall{{2.0, 0.0}, {5.0, 0.0}};
  CHECK(ray_segment_t({0.0, 1.0}, {1.0, 0.0}, wall) == kNoHit);  // parallel, 1 m off
  CHECK(ray_segment_t({0.0, 0.0}, {1.0, 0.0}, wall) == 2.0);     // collinear, ahead
  CHECK(ray_segment_t({7.0, 0.0}, {-1.0, 0.0}, wall) == 2.0);    // collinear, from the other end
  CHECK(ray_segment_t({3.0, 0.0}, {1.0, 0.0}, wall) == 0.0);     // starting on it
  CHECK(ray_segment_t({6.0, 0.0}, {1.0, 0.0}, wall) == kNoHit);  // collinear, behind
  const Segment point{{4.0, 0.0}, {4.0, 0.0}};
  CHECK(ray_segment_t({1.0, 0.0}, {1.0, 0.0}, point) == 3.0);    // a zero-length segment on the ray
  CHECK(ray_segment_t({1.0, 0.5}, {1.0, 0.0}, point) == kNoHit);
}

TEST_CASE("brute force takes the nearest hit within range - ties to the lowest index", "[geometry]") {
  const std::vector<Segment> walls = {{{5.0, -1.0}, {5.0, 1.0}}, {{3.0, -1.0}, {3.0, 1.0}},
                                      {{3.0, 0.0}, {4.0, 1.0}}};  // 2 touches 1 at (3, 0)
  const RayHit hit = ray_cast_brute_force(walls, {0.0, 0.0}, {1.0, 0.0}, 10.0);
  CHECK(hit.t_m == 3.0);
  CHECK(hit.segment == 1);
  CHECK(ray_cast_brute_force(walls, {0.0, 0.0}, {1.0, 0.0}, 2.0).segment == -1);
}

TEST_CASE("point/segment distance: interior - beyond the ends - degenerate", "[geometry]") {
  const Segment wall{{0.0, 0.0}, {4.0, 0.0}};
  CHECK(point_segment_distance({2.0, 3.0}, wall) == 3.0);
  CHECK(point_segment_distance({-3.0, 4.0}, wall) == 5.0);  // nearest point a
  CHECK(point_segment_distance({7.0, -4.0}, wall) == 5.0);  // nearest point b
  CHECK(point_segment_distance({1.0, 0.0}, wall) == 0.0);
  const Segment tilted{{0.0, 0.0}, {3.0, 4.0}};
  CHECK(point_segment_distance({4.0, -3.0}, tilted) == Approx(5.0).epsilon(1e-15));
  CHECK(point_segment_distance({3.0, 4.0}, {{1.0, 1.0}, {1.0, 1.0}}) == Approx(std::sqrt(13.0)));
}

TEST_CASE("polygon edges close the loop - fewer than 3 vertices is an error", "[geometry]") {
  const std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Segment> edges = polygon_segments(square);
  REQUIRE(edges.size() == 4);
  CHECK(edges[3].a.x_m == 0.0);
  CHECK(edges[3].a.y_m == 1.0);
  CHECK(edges[3].b.x_m == 0.0);
  CHECK(edges[3].b.y_m == 0.0);
  const std::vector<Vec2> line = {{0, 0}, {1, 0}};
  CHECK_THROWS_WITH(polygon_segments(line), Catch::Contains("at least 3 vertices"));
}
