// libio: the strict JSON reader (typed getters, defaults, unknown keys, bounds, pointers) and
// atomic file writes.
#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "psfc/io/atomic_file.hpp"
#include "psfc/io/json_reader.hpp"

using namespace psfc::io;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
fs::path scratch_dir() {
  const fs::path dir = fs::temp_directory_path() /
                       ("psfc-io-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(dir);
  return dir;
}
}  // namespace

TEST_CASE("the strict reader: typed getters and defaults and unknown keys", "[io]") {
  const json j = json::parse(R"({"name": "f", "size": [10, 10], "limit": 5, "flag": true, "sub": {"x": 1}})");
  JsonObjectReader r(j, "f.json");
  CHECK(r.string("name") == "f");
  CHECK(r.numbers<2>("size") == std::array<double, 2>{10, 10});
  CHECK(r.number("limit", kPositive) == 5.0);
  CHECK(r.number_or("missing", 2.5) == 2.5);
  CHECK(r.boolean("flag"));
  CHECK(r.integer_or("count", 3, 0, 10) == 3);
  JsonObjectReader sub = r.object("sub");
  CHECK(sub.integer("x", 0, 5) == 1);
  CHECK_NOTHROW(sub.finish());
  CHECK_NOTHROW(r.finish());

  JsonObjectReader partial(j, "f.json");
  (void)partial.string("name");
  CHECK_THROWS_WITH(partial.finish(), Catch::StartsWith("f.json: /flag: unknown key \"flag\" (known keys here: \"name\")"));
  JsonObjectReader wrong(j, "f.json");
  CHECK_THROWS_WITH(wrong.numbers<3>("size"), "f.json: /size: expected an array of 3 numbers, got 2 elements");
  CHECK_THROWS_WITH(wrong.number("limit", {.min = 0, .max = 1}), "f.json: /limit: expected a number in [0, 1], got 5");
  CHECK_THROWS_WITH(wrong.string("limit"), "f.json: /limit: expected a string, got an integer");
  CHECK_THROWS_WITH(wrong.number("nothing"), "f.json: (root): missing required key \"nothing\"");
  // Both bounds hold for non-negative literals (stored unsigned by nlohmann) and negative ones.
  const json ints = json::parse(R"({"zero": 0, "big": 7, "neg": -3, "huge": 18446744073709551615})");
  JsonObjectReader bounded(ints, "i.json");
  CHECK_THROWS_WITH(bounded.integer("zero", 1, 10), "i.json: /zero: expected an integer in [1, 10], got 0");
  CHECK_THROWS_WITH(bounded.integer("big", -10, -1), "i.json: /big: expected an integer in [-10, -1], got 7");
  CHECK_THROWS_WITH(bounded.integer("neg", 0, 10), "i.json: /neg: expected an integer in [0, 10], got -3");
  CHECK_THROWS_WITH(bounded.integer("huge", 0, 10), "i.json: /huge: expected an integer in [0, 10], got 18446744073709551615");
  CHECK(bounded.integer("neg", -5, -1) == -3);
  json inf = {{"x", std::numeric_limits<double>::infinity()}};
  JsonObjectReader infinite(inf, "g.json", "/deep");
  CHECK_THROWS_WITH(infinite.number("x"), "g.json: /deep/x: expected a finite number, got inf");
  CHECK(json_pointer_append("/a", "b/c~d") == "/a/b~1c~0d");
  const json walls = json::parse(R"({"walls": [[0, 0, 1, 1], [2, 2, 3, 3]], "bad": [[0, 0, 1], [1, 2, 3, "x"]]})");
  JsonObjectReader w(walls, "w.json");
  CHECK(w.number_tuples<4>("walls") == std::vector<std::array<double, 4>>{{0, 0, 1, 1}, {2, 2, 3, 3}});
  CHECK_THROWS_WITH(w.number_tuples<4>("bad"), "w.json: /bad/0: expected an array of 4 numbers, got 3 elements");
  CHECK_THROWS_WITH(w.number_tuples<3>("bad"), "w.json: /bad/1: expected an array of 3 numbers, got 4 elements");
}

TEST_CASE("write_file_atomically replaces the file and reports failures", "[io]") {
  const fs::path path = scratch_dir() / "atomic.txt";
  write_file_atomically(path, "one");
  write_file_atomically(path, "two");
  std::ifstream in(path);
  std::string s;
  in >> s;
  CHECK(s == "two");
  CHECK_THROWS_WITH(write_file_atomically(scratch_dir() / "no-dir" / "x.txt", "x"), Catch::Contains("no-dir"));
}
