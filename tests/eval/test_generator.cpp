// The field generator (generator.hpp): the same bits for the same seed whatever the set's size,
// every family valid (the loader's round trip), solvable, clear of everything by the clearance,
// its time limit the planner's rule, different seeds different fields, options checked, and
// a pinned fingerprint of the output that makes a change of it visible (then bump
// kGeneratorVersion).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "psfc/eval/generator.hpp"
#include "psfc/eval/planner.hpp"
#include "psfc/io/input_error.hpp"

using namespace psfc::eval;

namespace {

GeneratorOptions family(Family f) {
  GeneratorOptions o;
  o.family = f;
  return o;
}

std::string text(const Field& f) { return to_json(f).dump(); }

bool inside(const std::vector<Vec2>& polygon, Vec2 p) {  // even-odd rule
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m) && p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m) in = !in;
  }
  return in;
}

// Brute force: the least distance from p to any segment of the field, 0 inside an obstacle.
double clearance_of(const Field& f, Vec2 p) {
  for (const auto& polygon : f.obstacles) {
    if (inside(polygon, p)) return 0.0;
  }
  double least = kNoHit;
  for (const Segment& s : field_segments(f)) least = std::min(least, point_segment_distance(p, s));
  return least;
}

// FNV-1a, 64 bits: a fingerprint of text that is the same on every platform.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

void check_field(const GeneratorOptions& o, const Field& f, std::uint64_t seed, std::size_t index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-s%llu-%04zu", std::string(to_string(o.family)).c_str(),
                static_cast<unsigned long long>(seed), index);
  CHECK(f.name == name);
  CHECK_FALSE(f.description.empty());
  CHECK(f.width_m == o.width_m);
  CHECK(f.height_m == o.height_m);
  // Valid for the loader, and its JSON round-trips.
  const Field again = field_from_json(to_json(f), "generated.json");
  CHECK(to_json(again) == to_json(f));
  // The start and every target keep the clearance from every segment.
  CHECK(clearance_of(f, {f.start.x_m, f.start.y_m}) >= o.clearance_m);
  for (const Vec2& t : f.targets) CHECK(clearance_of(f, t) >= o.clearance_m);
  // Solvable, and the time limit is the rule's on the longest leg.
  const PlanResult plan = plan_route(f);
  CHECK(plan.solvable);
  CHECK(f.time_limit_s == time_limit_for_leg_s(plan.longest_leg_m()));
  // Situations: distinct bbcs in order.
  CHECK(std::set<int>(f.situations.begin(), f.situations.end()).size() == f.situations.size());
  CHECK(std::is_sorted(f.situations.begin(), f.situations.end()));
  for (const int s : f.situations) CHECK((s >= 0 && s <= 7));
}

}  // namespace

TEST_CASE("generator: every family gives valid, solvable fields that keep the clearance", "[generator]") {
  for (const std::string_view name : kFamilyNames) {
    const GeneratorOptions o = family(family_from_string(name));
    for (std::size_t i = 0; i < 25; ++i) {
      INFO(name << " field " << i);
      const Field f = generate_field(o, 3, i);
      check_field(o, f, 3, i);
      const std::size_t targets = f.targets.size();
      switch (o.family) {
        case Family::office: CHECK((targets == 1 || targets == 2)); break;
        case Family::tour: CHECK((targets >= 3 && targets <= 5)); break;
        default: CHECK(targets == 1); break;
      }
    }
  }
}

TEST_CASE("generator: a set's field k is the same bits whatever the set's size and first index", "[generator]") {
  for (const std::string_view name : kFamilyNames) {
    INFO(name);
    const GeneratorOptions o = family(family_from_string(name));
    const std::vector<Field> small = generate_fields(o, 42, 4);
    const std::vector<Field> large = generate_fields(o, 42, 9);
    const std::vector<Field> tail = generate_fields(o, 42, 3, 6);
    REQUIRE(small.size() == 4);
    for (std::size_t i = 0; i < small.size(); ++i) CHECK(text(small[i]) == text(large[i]));
    for (std::size_t i = 0; i < tail.size(); ++i) CHECK(text(tail[i]) == text(large[6 + i]));
    CHECK(text(generate_field(o, 42, 2)) == text(large[2]));
    std::size_t calls = 0;
    (void)generate_fields(o, 42, 3, 0, [&](std::size_t done) { CHECK(done == ++calls); });
    CHECK(calls == 3);
  }
}

TEST_CASE("generator: different seeds and different indices give different fields", "[generator]") {
  for (const std::string_view name : kFamilyNames) {
    INFO(name);
    const GeneratorOptions o = family(family_from_string(name));
    std::set<std::string> layouts;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      for (std::size_t i = 0; i < 4; ++i) {
        nlohmann::json j = to_json(generate_field(o, seed, i));
        j.erase("name");
        j.erase("description");
        layouts.insert(j.dump());
      }
    }
    CHECK(layouts.size() == 16);
  }
}

TEST_CASE("generator: a 10 x 10 m office's geometry stays under 1 MB", "[generator]") {
  const GeneratorOptions office;
  GeneratorOptions dense = office;
  dense.density = 1.0;
  for (const GeneratorOptions& o : {office, dense}) {
    for (std::size_t i = 0; i < 12; ++i) {
      const World w = make_world(generate_field(o, 9, i));
      INFO(w.field.name << " at density " << o.density << ": " << w.geometry->segments.size() << " segments");
      CHECK(w.geometry->memory_bytes() < 1'000'000u);
    }
  }
}

TEST_CASE("generator: options shape the fields: size, clearance, targets, rooms, corridor width", "[generator]") {
  GeneratorOptions big;
  big.width_m = 20.0;
  big.height_m = 14.0;
  check_field(big, generate_field(big, 1, 0), 1, 0);

  GeneratorOptions wide_berth;
  wide_berth.clearance_m = 1.0;
  for (std::size_t i = 0; i < 5; ++i) check_field(wide_berth, generate_field(wide_berth, 1, i), 1, i);

  GeneratorOptions three = family(Family::pillars);
  three.target_count = 3;
  CHECK(generate_field(three, 1, 0).targets.size() == 3);
  GeneratorOptions office_four;
  office_four.target_count = 4;
  CHECK(generate_field(office_four, 1, 0).targets.size() == 4);

  GeneratorOptions rooms = family(Family::rooms);
  rooms.room_count = 4;
  rooms.door_width_m = 0.8;
  GeneratorOptions narrow = family(Family::corridor);
  narrow.corridor_width_m = 1.0;
  narrow.clearance_m = 0.45;
  const std::pair<GeneratorOptions, std::vector<std::string>> described[] = {{rooms, {"4 rooms, ", " doors of 0.8 m"}},
                                                                             {narrow, {"width 1 m"}}};
  for (const auto& [options, words] : described) {
    for (std::size_t i = 0; i < 5; ++i) {
      const Field f = generate_field(options, 1, i);
      check_field(options, f, 1, i);
      for (const std::string& w : words) CHECK_THAT(f.description, Catch::Matchers::Contains(w));
    }
  }
}

TEST_CASE("generator: options out of range are refused, naming the option", "[generator]") {
  struct Case {
    const char* option;
    void (*spoil)(GeneratorOptions&);
  };
  const Case cases[] = {
      {"width_m", [](GeneratorOptions& o) { o.width_m = 3.0; }},
      {"height_m", [](GeneratorOptions& o) { o.height_m = 101.0; }},
      {"density", [](GeneratorOptions& o) { o.density = 1.5; }},
      {"density", [](GeneratorOptions& o) { o.density = std::nan(""); }},
      {"clearance_m", [](GeneratorOptions& o) { o.clearance_m = 0.2; }},
      {"corridor_width_m", [](GeneratorOptions& o) { o.corridor_width_m = 0.5; }},
      {"corridor_width_m", [](GeneratorOptions& o) { o.family = Family::corridor, o.corridor_width_m = 1.0; }},
      {"door_width_m", [](GeneratorOptions& o) { o.door_width_m = 0.4; }},
      {"target_count", [](GeneratorOptions& o) { o.target_count = 17; }},
      {"target_count", [](GeneratorOptions& o) { o.family = Family::u_trap, o.target_count = 2; }},
      {"target_count", [](GeneratorOptions& o) { o.family = Family::tour, o.target_count = 1; }},
      {"room_count", [](GeneratorOptions& o) { o.room_count = 1; }},
  };
  for (const Case& c : cases) {
    GeneratorOptions o;
    c.spoil(o);
    const auto problem = check_generator_options(o);
    REQUIRE(problem);
    CHECK(problem->option == c.option);
    CHECK_THROWS_WITH(generate_field(o, 1, 0), Catch::Matchers::StartsWith(std::string("generator option ") + c.option));
  }
  CHECK_FALSE(check_generator_options({}));
  // Valid options that leave no room: the field cannot be drawn, said as such.
  GeneratorOptions cramped = family(Family::rooms);
  cramped.width_m = cramped.height_m = 4.0;
  cramped.room_count = 12;
  CHECK_THROWS_WITH(generate_field(cramped, 1, 0), Catch::Matchers::Contains("too little room"));
}

TEST_CASE("generator: family names and the options' JSON round-trip, and faults name the JSON path", "[generator]") {
  for (std::size_t i = 0; i < kFamilyNames.size(); ++i) {
    CHECK(to_string(family_from_string(kFamilyNames[i])) == kFamilyNames[i]);
    CHECK(static_cast<std::size_t>(family_from_string(kFamilyNames[i])) == i);
  }
  CHECK_THROWS_WITH(family_from_string("castle"), Catch::Matchers::Contains("office, corridor, rooms, u_trap, pillars, tour"));

  GeneratorOptions o = family(Family::rooms);
  o.width_m = 12.0;
  o.density = 0.25;
  o.door_width_m = 0.9;
  o.room_count = 5;
  o.target_count = 2;
  CHECK(to_json(generator_options_from_json(to_json(o), "e.json")) == to_json(o));
  CHECK(to_json(o)["generator_version"] == kGeneratorVersion);

  auto expect_error = [](const nlohmann::json& j, const std::string& path) {
    try {
      (void)generator_options_from_json(j, "e.json", "/fields/generator");
      FAIL("no error for " << j.dump());
    } catch (const psfc::io::InputError& e) {
      CHECK(e.file() == "e.json");
      CHECK(e.json_path() == path);
    }
  };
  expect_error({{"family", "castle"}}, "/fields/generator/family");
  expect_error({{"family", "office"}, {"density", 2.0}}, "/fields/generator/density");
  expect_error({{"family", "office"}, {"size", {10.0, 2.0}}}, "/fields/generator/size/1");
  expect_error({{"family", "office"}, {"colour", "red"}}, "/fields/generator/colour");
  expect_error({{"family", "office"}, {"generator_version", kGeneratorVersion + 1}}, "/fields/generator/generator_version");
  expect_error({{"family", "corridor"}, {"corridor_width_m", 1.0}}, "/fields/generator/corridor_width_m");
}

TEST_CASE("generator: the output is pinned: a change of it must bump kGeneratorVersion", "[generator]") {
  // If this fails, generate_field's output changed: bump kGeneratorVersion (generator.hpp) and
  // write the new fingerprints here, so that experiments recorded with the old version are not
  // silently given other fields.
  REQUIRE(kGeneratorVersion == 1);
  std::string all;
  for (const std::string_view name : kFamilyNames) {
    const GeneratorOptions o = family(family_from_string(name));
    std::string texts;
    for (std::size_t i = 0; i < 5; ++i) texts += text(generate_field(o, 1, i));
    INFO(name << " fingerprint " << fnv1a(texts));
    all += std::string(name) + " " + std::to_string(fnv1a(texts)) + "\n";
  }
  CHECK(all ==
        "office 3789203572704358757\n"
        "corridor 854183055074355267\n"
        "rooms 1509778667226520526\n"
        "u_trap 1762543683326999990\n"
        "pillars 2419503011305938346\n"
        "tour 10024926532690973279\n");
}
