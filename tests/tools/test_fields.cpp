// psfc-fields, run through its command line: generate writes loadable fields, the same bytes for
// the same seed whatever --count and --first; check reports solvability, lengths and limits with
// the exit status; draw writes real PNGs; bad input and misuse exit with status 2.
#include <catch2/catch.hpp>

#include <cairo.h>

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "psfc/eval/field.hpp"
#include "psfc/eval/planner.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;
using psfc::test::fresh_dir;
using psfc::test::run_tool;
using psfc::test::slurp;
using psfc::test::write_text;

namespace {
const fs::path kFields = fs::path(PSFC_SOURCE_DIR) / "experiments" / "fields";
const std::string kExe = PSFC_FIELDS_EXE;

// "prefix0007" and the like, without the string concatenations GCC 12 misreads (-Wrestrict).
std::string numbered(const char* prefix, int i, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%s%0*d", prefix, digits, i);
  return text;
}

std::string hand_fields() {
  std::string list;
  for (int i = 1; i <= 15; ++i) {
    list += ' ';
    list += (kFields / (numbered("field", i, 2) + ".json")).string();
  }
  return list;
}

}  // namespace

TEST_CASE("generate writes one loadable field per index, the same bytes whatever --count and --first") {
  const fs::path dir = fresh_dir("fields-generate");
  const auto r = run_tool(kExe, "generate --family office --count 5 --seed 3 --out " + (dir / "a").string(), dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  CHECK_THAT(r.out, Catch::Matchers::Contains("5 office fields 0..4") && Catch::Matchers::Contains("seed 3"));
  for (int i = 0; i < 5; ++i) {
    const fs::path file = dir / "a" / (numbered("office-s3-", i, 4) + ".json");
    INFO(file);
    REQUIRE(fs::exists(file));
    const psfc::eval::Field f = psfc::eval::load_field(file);
    CHECK(f.name == file.stem().string());
    CHECK(psfc::eval::plan_route(f).solvable);
  }
  CHECK(std::distance(fs::directory_iterator(dir / "a"), fs::directory_iterator()) == 5);

  const auto more = run_tool(kExe, "generate --family office --count 8 --seed 3 --out " + (dir / "b").string(), dir);
  REQUIRE(more.status == 0);
  const auto part = run_tool(kExe, "generate --family office --count 2 --first 3 --seed 3 --out " + (dir / "c").string(), dir);
  REQUIRE(part.status == 0);
  for (int i = 0; i < 5; ++i) {
    const std::string name = numbered("office-s3-", i, 4) + ".json";
    CHECK(slurp(dir / "a" / name) == slurp(dir / "b" / name));
    if (i >= 3) CHECK(slurp(dir / "a" / name) == slurp(dir / "c" / name));
  }
  CHECK_FALSE(fs::exists(dir / "c" / "office-s3-0000.json"));

  // The options reach the generator: a 12 x 8 m rooms field with 3 rooms and 0.8 m doors.
  const auto rooms = run_tool(kExe, "generate --family rooms --count 1 --seed 1 --size 12,8 --rooms 3 --door-width 0.8 --targets 2 --out " +
                                        (dir / "r").string(), dir);
  INFO(rooms.err);
  REQUIRE(rooms.status == 0);
  const psfc::eval::Field f = psfc::eval::load_field(dir / "r" / "rooms-s1-0000.json");
  CHECK(f.width_m == 12.0);
  CHECK(f.height_m == 8.0);
  CHECK(f.targets.size() == 2);
  CHECK_THAT(f.description, Catch::Matchers::Contains("3 rooms") && Catch::Matchers::Contains("doors of 0.8 m"));
}

TEST_CASE("check: the fifteen hand fields are all solvable, with lengths and the rule's limits") {
  const fs::path dir = fresh_dir("fields-check");
  const auto r = run_tool(kExe, "check" + hand_fields(), dir);
  INFO(r.err);
  CHECK(r.status == 0);
  for (int i = 1; i <= 15; ++i) {
    const std::string name = numbered("field", i, 2);
    CHECK_THAT(r.out, Catch::Matchers::Contains(name + " "));
  }
  CHECK(r.out.find(" no ") == std::string::npos);
  CHECK_THAT(r.out, Catch::Matchers::Contains("15 fields, all solvable"));
  // field11 has three legs, written as a sum (the second round a pillar: test_planner.cpp).
  CHECK_THAT(r.out, Catch::Matchers::Contains("6.00 + 6.2") && Catch::Matchers::Contains(" + 6.00"));

  const auto j = run_tool(kExe, "check --json" + hand_fields(), dir);
  REQUIRE(j.status == 0);
  const auto json = nlohmann::json::parse(j.out);
  REQUIRE(json.size() == 15);
  for (const auto& f : json) {
    CHECK(f["solvable"] == true);
    CHECK(f["failed_target"] == -1);
    double total = 0.0, longest = 0.0;
    for (const auto& l : f["leg_length_m"]) {
      total += l.get<double>();
      longest = std::max(longest, l.get<double>());
    }
    CHECK(f["total_length_m"].get<double>() == Approx(total));
    CHECK(f["time_limit_s"].get<double>() == psfc::eval::time_limit_for_leg_s(longest));
  }
  CHECK(json[0]["field"] == "field01");
  CHECK(json[0]["field_time_limit_s"] == 60.0);
}

TEST_CASE("check: a field walled in two exits 1 and names the target, a bad file exits 2 with its path") {
  const fs::path dir = fresh_dir("fields-check-bad");
  write_text(dir / "split.json", R"({"name": "split", "walls": [[5, 0, 5, 10]], "start": [2, 5, 0], "targets": [[3, 3], [8, 5]]})");
  const auto split = run_tool(kExe, "check " + (kFields / "field01.json").string() + " " + (dir / "split.json").string(), dir);
  CHECK(split.status == 1);
  CHECK_THAT(split.out, Catch::Matchers::Contains("split") && Catch::Matchers::Contains("no (T2)"));
  CHECK_THAT(split.out, Catch::Matchers::Contains("SOME NOT SOLVABLE"));

  write_text(dir / "bad.json", R"({"name": "bad", "start": [1, 1], "targets": [[5, 5]]})");
  const auto bad = run_tool(kExe, "check " + (dir / "bad.json").string(), dir);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Matchers::StartsWith("psfc-fields: " + (dir / "bad.json").string() + ": /start"));
  CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
  CHECK(bad.out.empty());
  const auto missing = run_tool(kExe, "check " + (dir / "nosuch.json").string(), dir);
  CHECK(missing.status == 2);
  CHECK_THAT(missing.err, Catch::Matchers::Contains("nosuch.json"));
}

TEST_CASE("check and draw refuse every file of the field bad-input corpus: status 2, one line with file and path") {
  const fs::path dir = fresh_dir("fields-corpus");
  const fs::path corpus = fs::path(PSFC_SOURCE_DIR) / "tests" / "bad-inputs" / "field";
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    if (entry.path().extension() != ".expect") continue;
    fs::path input = entry.path();
    input.replace_extension(".json");
    if (!fs::exists(input)) continue;
    const std::string expect = slurp(entry.path());
    const std::string path = expect.substr(0, expect.find('\n'));
    for (const std::string& command : {std::string("check "), "draw --out " + (dir / "pics").string() + " "}) {
      INFO(command << input);
      const auto r = run_tool(kExe, command + input.string(), dir);
      CHECK(r.status == 2);
      CHECK_THAT(r.err, Catch::Matchers::StartsWith("psfc-fields: " + input.string()));
      if (path != "-") CHECK_THAT(r.err, Catch::Matchers::Contains(path));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
    ++cases;
  }
  CHECK(cases >= 40);
  CHECK_FALSE(fs::exists(dir / "pics"));
}

TEST_CASE("draw: one real PNG per field, of the expected size, with the path drawn") {
  const fs::path dir = fresh_dir("fields-draw");
  const auto r = run_tool(kExe, "draw " + (kFields / "field10.json").string() + " " + (kFields / "field15.json").string() +
                                    " --out " + (dir / "pics").string(), dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  for (const char* name : {"field10.png", "field15.png"}) {
    INFO(name);
    CHECK(slurp(dir / "pics" / name).substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
    cairo_surface_t* s = cairo_image_surface_create_from_png((dir / "pics" / name).c_str());
    REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
    CHECK(cairo_image_surface_get_width(s) == 860);
    CHECK(cairo_image_surface_get_height(s) == 700);
    // The first leg's centre line is drawn opaque in its colour, (0.12, 0.47, 0.71): at least
    // the length of the leg (over 3.5 m, 60 px a metre) in pixels of that colour.
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    int path_pixels = 0;
    for (int y = 0; y < cairo_image_surface_get_height(s); ++y) {
      for (const unsigned char* px = data + y * stride; px < data + y * stride + 4 * cairo_image_surface_get_width(s); px += 4) {
        path_pixels += std::abs(px[2] - 31) < 12 && std::abs(px[1] - 120) < 12 && std::abs(px[0] - 181) < 12;  // B, G, R, X
      }
    }
    cairo_surface_destroy(s);
    CHECK(path_pixels > 210);
  }
}

TEST_CASE("misuse and invalid options exit with status 2 and say why") {
  const fs::path dir = fresh_dir("fields-misuse");
  struct Case {
    std::string arguments, words;
  };
  const std::string out = " --out " + (dir / "x").string();
  for (const Case& c : {Case{"", "usage: psfc-fields"},
                        Case{"generate --family castle --count 1 --seed 1" + out, "castle"},
                        Case{"generate --family office --count 0 --seed 1" + out, "--count"},
                        Case{"generate --family office --count 1 --seed 1 --density 2" + out, "density"},
                        Case{"generate --family corridor --count 1 --seed 1 --corridor-width 1.0" + out, "corridor_width_m"},
                        Case{"generate --family u_trap --count 1 --seed 1 --targets 2" + out, "target_count"},
                        Case{"generate --family office --count 1 --seed 1 --size 10" + out, "--size"},
                        Case{"check", "fields"},
                        Case{"draw " + (kFields / "field01.json").string(), "--out"}}) {
    INFO(c.arguments);
    const auto r = run_tool(kExe, c.arguments, dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Matchers::Contains(c.words));
  }
  CHECK_FALSE(fs::exists(dir / "x"));
}
