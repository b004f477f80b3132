// Field files (SPEC §3): the strict reader and every validation error, with file and JSON path.
#include <catch2/catch.hpp>

#include <string>

#include "psfc/io/json_reader.hpp"
#include "psfc/eval/field.hpp"

using namespace psfc::eval;
using psfc::io::InputError;

namespace {

nlohmann::json good() {
  return nlohmann::json::parse(R"({
    "name": "t", "description": "a test field", "size": [10, 8],
    "walls": [[2, 2, 2, 6]], "obstacles": [[[6, 6], [7, 6], [7, 7]]],
    "start": [1, 1, 0.5], "targets": [[5, 5], [8, 2]], "time_limit_s": 30, "situations": [0, 4]})");
}

// Expects an InputError whose file, JSON path and message are as given.
void expect_error(const nlohmann::json& j, const std::string& path, const std::string& words) {
  try {
    (void)field_from_json(j, "bad.json");
    FAIL("no error for " << j.dump());
  } catch (const InputError& e) {
    CHECK(e.file() == "bad.json");
    CHECK(e.json_path() == path);
    CHECK_THAT(e.message(), Catch::Matchers::Contains(words));
    CHECK_THAT(std::string(e.what()), Catch::Matchers::StartsWith("bad.json: " + (path.empty() ? std::string("(root)") : path)));
  }
}

}  // namespace

TEST_CASE("field: a good field reads every key", "[field]") {
  const Field f = field_from_json(good(), "good.json");
  CHECK(f.name == "t");
  CHECK(f.description == "a test field");
  CHECK(f.width_m == 10.0);
  CHECK(f.height_m == 8.0);
  REQUIRE(f.walls.size() == 1);
  CHECK(f.walls[0].b.y_m == 6.0);
  REQUIRE(f.obstacles.size() == 1);
  CHECK(f.obstacles[0].size() == 3);
  CHECK(f.start.heading_rad == 0.5);
  REQUIRE(f.targets.size() == 2);
  CHECK(f.targets[1].x_m == 8.0);
  CHECK(f.time_limit_s == 30.0);
  CHECK(f.situations == std::vector<int>{0, 4});
  CHECK(f.file == "good.json");
}

TEST_CASE("field: defaults are a 10x10 m office, 60 s per target, no walls", "[field]") {
  const Field f = field_from_json(nlohmann::json::parse(R"({"name": "m", "start": [1, 1, 0], "targets": [[9, 9]]})"), "m.json");
  CHECK(f.width_m == 10.0);
  CHECK(f.height_m == 10.0);
  CHECK(f.time_limit_s == 60.0);
  CHECK(f.walls.empty());
  CHECK(f.situations.empty());
}

TEST_CASE("field: to_json round-trips", "[field]") {
  const Field f = field_from_json(good(), "good.json");
  const Field g = field_from_json(to_json(f), "again.json");
  CHECK(to_json(g) == to_json(f));
}

TEST_CASE("field: the world has the outer walls, the walls and the obstacle edges", "[field]") {
  const World w = make_world(field_from_json(good(), "good.json"));
  CHECK(w.geometry->segments.size() == 4u + 1u + 3u);
  CHECK(w.geometry->width_m == 10.0);
  CHECK(w.geometry->height_m == 8.0);
}

TEST_CASE("field: bad fields name the file and the JSON path", "[field]") {
  SECTION("unknown key") {
    auto j = good();
    j["colour"] = "red";
    expect_error(j, "/colour", "colour");
  }
  SECTION("wrong type of name") {
    auto j = good();
    j["name"] = 3;
    expect_error(j, "/name", "string");
  }
  SECTION("missing start") {
    auto j = good();
    j.erase("start");
    expect_error(j, "", "start");  // a missing key is reported at its object, here the root
  }
  SECTION("start with two numbers") {
    auto j = good();
    j["start"] = {1, 1};
    expect_error(j, "/start", "3");
  }
  SECTION("wall with a string coordinate") {
    auto j = good();
    j["walls"][0][2] = "x";
    expect_error(j, "/walls/0/2", "number");
  }
  SECTION("zero-length wall") {
    auto j = good();
    j["walls"].push_back({3, 3, 3, 3});
    expect_error(j, "/walls/1", "zero length");
  }
  SECTION("polygon with two points") {
    auto j = good();
    j["obstacles"].push_back({{1, 7}, {2, 7}});
    expect_error(j, "/obstacles/1", "at least 3 points");
  }
  SECTION("polygon with a repeated point") {
    auto j = good();
    j["obstacles"][0] = {{6, 6}, {6, 6}, {7, 7}};
    expect_error(j, "/obstacles/0/1", "zero length");
  }
  SECTION("start outside the field") {
    auto j = good();
    j["start"] = {11, 1, 0};
    expect_error(j, "/start", "outside");
  }
  SECTION("start with the body on a wall") {
    auto j = good();
    j["start"] = {2.15, 3, 0};
    expect_error(j, "/start", "overlaps wall /walls/0");
  }
  SECTION("start with the body on the outer wall") {
    auto j = good();
    j["start"] = {0.1, 3, 0};
    expect_error(j, "/start", "outer wall");
  }
  SECTION("start inside an obstacle") {
    auto j = good();
    j["obstacles"][0] = {{4, 0.5}, {9, 0.5}, {9, 4}, {4, 4}};
    j["start"] = {6, 2, 0};
    expect_error(j, "/start", "overlaps obstacle /obstacles/0");
  }
  SECTION("target inside an obstacle") {
    auto j = good();
    j["targets"][1] = {6.8, 6.3};
    expect_error(j, "/targets/1", "inside obstacle /obstacles/0");
  }
  SECTION("target outside the field") {
    auto j = good();
    j["targets"][0] = {5, 8.5};
    expect_error(j, "/targets/0", "outside");
  }
  SECTION("no targets") {
    auto j = good();
    j["targets"] = nlohmann::json::array();
    expect_error(j, "/targets", "at least one target");
  }
  SECTION("zero time limit") {
    auto j = good();
    j["time_limit_s"] = 0;
    expect_error(j, "/time_limit_s", "");
  }
  SECTION("negative time limit") {
    auto j = good();
    j["time_limit_s"] = -5;
    expect_error(j, "/time_limit_s", "");
  }
  SECTION("situation outside 0..7") {
    auto j = good();
    j["situations"] = {0, 8};
    expect_error(j, "/situations/1", "0..7");
  }
  SECTION("situation of the wrong type") {
    auto j = good();
    j["situations"] = {"bbc3"};
    expect_error(j, "/situations/0", "integer");
  }
  SECTION("negative size") {
    auto j = good();
    j["size"] = {-1, 10};
    expect_error(j, "/size/0", "");
  }
  SECTION("wrong format name") {
    auto j = good();
    j["format"] = "psfc-rule-table";
    expect_error(j, "/format", "psfc-field");
  }
}

TEST_CASE("field: a malformed file names the file", "[field]") {
  try {
    (void)load_field(std::string(PSFC_FIELDS_DIR) + "/no-such-field.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.file(), Catch::Matchers::Contains("no-such-field.json"));
  }
}

TEST_CASE("field: the simulator's limits are refused with the path and the limit", "[field][limits]") {
  nlohmann::json j = good();
  j["size"] = {10.0, 333333.0};  // the fuzzers' out-of-memory field
  expect_error(j, "/size/1", "at most 1000 m");
  j["size"] = {1000.5, 10.0};
  expect_error(j, "/size/0", "at most 1000 m");

  // One wall too many: 4 outer walls + walls beyond kMaxFieldSegments.
  nlohmann::json many = good();
  many["obstacles"] = nlohmann::json::array();
  many["walls"] = nlohmann::json::array();
  for (std::size_t i = 0; i + kOuterWallCount < kMaxFieldSegments + 1; ++i) many["walls"].push_back({9.0, 7.0, 9.5, 7.5});
  expect_error(many, "/walls", "at most 65534 segments");
  // Within the limit by walls alone, beyond it with the obstacle's 3 edges.
  many["walls"].erase(many["walls"].begin(), many["walls"].begin() + 2);
  many["obstacles"] = good()["obstacles"];
  expect_error(many, "/obstacles", "got 65536: 4 outer walls + 65529 walls + 3 obstacle edges");
  // At the limit: accepted and built.
  many["walls"].erase(many["walls"].begin(), many["walls"].begin() + 2);
  const World w = make_world(field_from_json(many, "many.json"));
  CHECK(w.geometry->segments.size() == kMaxFieldSegments);

  // The library refuses the same without a file.
  CHECK_THROWS_WITH(make_field_geometry(1001.0, 10.0, {}), Catch::Contains("at most 1000"));
}

