// SPEC §4.5 SFCR and §7 rule-table files: round trip, subsets, every bad-input case.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>

#include <unistd.h>

#include "psfc/cdb/cdb.hpp"

using namespace psfc::cdb;
using psfc::io::InputError;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path scratch_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("psfc-cdb-test-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

json valid_table_json() {
  return json::parse(R"({
    "format": "psfc-rule-table", "version": 1, "name": "hand-made",
    "inputs": ["d_front","d_left","d_right","d_goal","delta_goal"],
    "behaviours": ["obs","lwall","rwall","goal"],
    "memberships": {"d_front": {"a": 0.7, "b": 1.3}, "d_left": {"a": 0.4, "b": 0.8},
                    "d_right": {"a": 0.4, "b": 0.8}, "d_goal": {"a": 0.8, "b": 1.2},
                    "delta_goal": {"c": 0.19634954084936207}},
    "t_norm": "product", "bbc_threshold": 0.1, "base": "sfcr",
    "bbcs": [
      {"bbc": 7, "codes": {"obs": [1,0,0,0,0], "lwall": [-1,1,0,0,0], "rwall": [-1,0,1,0,0], "goal": [-1,-1,-1,0,1]}},
      {"bbc": 5, "codes": {"obs": [1,0,0,-1,0], "rwall": [0,0,1,0,0], "goal": [-1,0,-1,0,0]}}
    ],
    "provenance": {"experiment": "experiments/bbc7.json", "seed": 12, "fitness": 1.25}
  })");
}

RuleTable random_table(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> code(-1, 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RuleTable t;
  t.name = "random \"quoted\" / name";
  t.t_norm = u(rng) < 0.5 ? TNorm::min : TNorm::product;
  t.bbc_threshold = u(rng) * 0.9;
  auto near = [&] {
    const double a = u(rng) * 1.5;
    return NearTerm{a, a + 0.01 + u(rng)};
  };
  t.memberships = {near(), near(), near(), near(), 0.01 + u(rng)};
  for (int k = 0; k < kBbcCount; ++k) {
    for (int b = 0; b < kBehaviourCount; ++b) {
      if (!is_active(k, static_cast<Behaviour>(b))) continue;
      for (auto& c : t.bbcs[k].codes[b]) c = static_cast<std::int8_t>(code(rng));
    }
  }
  t.from_file.fill(true);
  t.provenance = {{"seed", 1234567890123ULL}, {"fitness", 0.1 + 0.2}, {"fields", {"field01", "field06"}},
                  {"nested", {{"time_s", 12.5}}}};
  return t;
}

// Expects InputError from loading `j` (as file "t.json") at `path` with `message` in it.
void expect_error(const json& j, const std::string& path, const std::string& message) {
  INFO("expected " << path << ": " << message);
  try {
    (void)rule_table_from_json(j, "t.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "t.json");
    CHECK(e.json_path() == path);
    CHECK_THAT(e.message(), Catch::Contains(message));
    CHECK_THAT(e.what(), Catch::StartsWith("t.json: " + (path.empty() ? std::string("(root)") : path) + ": "));
  }
}

json with(std::function<void(json&)> change) {
  json j = valid_table_json();
  change(j);
  return j;
}

}  // namespace

TEST_CASE("SFCR is SPEC 4.5 in every bbc", "[rule_table]") {
  const RuleTable t = sfcr();
  CHECK(t.name == "sfcr");
  CHECK(t.memberships == Memberships{});
  CHECK(t.t_norm == TNorm::min);
  CHECK(t.bbc_threshold == 0.0);
  for (int k = 0; k < kBbcCount; ++k) {
    const auto& c = t.bbcs[k].codes;
    CHECK(c[0] == ((k & 4) ? RuleCode{1, 0, 0, 0, 0} : RuleCode{}));
    CHECK(c[1] == ((k & 2) ? RuleCode{0, 1, 0, 0, 0} : RuleCode{}));
    CHECK(c[2] == ((k & 1) ? RuleCode{0, 0, 1, 0, 0} : RuleCode{}));
    CHECK(c[3] == RuleCode{-1, -1, -1, 0, 0});
  }
  CHECK(named_table("sfcr") == t);
  CHECK_THROWS_WITH(named_table("ffcr"), Catch::Contains("unknown rule table \"ffcr\"") && Catch::Contains("\"sfcr\""));
}

TEST_CASE("tables built in code are checked by the Controller", "[rule_table][controller]") {
  RuleTable t = sfcr();
  t.memberships.d_left = {0.8, 0.8};
  CHECK_THROWS_WITH(Controller(t), Catch::Contains("NEAR of d_left needs 0 <= a < b"));
  t = sfcr();
  t.memberships.aligned_c_rad = 0.0;
  CHECK_THROWS_WITH(Controller(t), Catch::Contains("ALIGNED needs c > 0"));
  t = sfcr();
  t.bbc_threshold = 1.0;
  CHECK_THROWS_AS(Controller(t), std::invalid_argument);
  t = sfcr();
  t.bbcs[6].codes[1][2] = 3;
  CHECK_THROWS_WITH(Controller(t), Catch::Contains("bbc 6 lwall: code 3 is outside {-1, 0, 1}"));
  Controller c(sfcr());
  BbcRules bad;
  bad.codes[3][0] = -2;
  CHECK_THROWS_AS(c.set_bbc_rules(0, bad), std::invalid_argument);
  CHECK(c.rules().bbcs[0] == sfcr().bbcs[0]);  // unchanged after the refusal
}

TEST_CASE("a hand-written table loads as written", "[rule_table]") {
  const RuleTable t = rule_table_from_json(valid_table_json(), "t.json");
  CHECK(t.name == "hand-made");
  CHECK(t.memberships.d_front == NearTerm{0.7, 1.3});
  CHECK(t.memberships.aligned_c_rad == std::numbers::pi / 16);
  CHECK(t.t_norm == TNorm::product);
  CHECK(t.bbc_threshold == 0.1);
  CHECK(t.bbcs[7].codes[1] == RuleCode{-1, 1, 0, 0, 0});
  CHECK(t.bbcs[7].codes[3] == RuleCode{-1, -1, -1, 0, 1});
  CHECK(t.bbcs[5].codes[0] == RuleCode{1, 0, 0, -1, 0});
  CHECK(t.bbcs[5].codes[1] == RuleCode{});
  CHECK(t.provenance["seed"] == 12);
}

TEST_CASE("a subset table takes the other bbcs from its base", "[rule_table]") {
  const RuleTable t = rule_table_from_json(valid_table_json(), "t.json");
  const RuleTable base = sfcr();
  for (int k = 0; k < kBbcCount; ++k) {
    INFO("bbc " << k);
    CHECK(t.from_file[k] == (k == 5 || k == 7));
    if (k != 5 && k != 7) CHECK(t.bbcs[k] == base.bbcs[k]);
  }
  CHECK(t.base == "sfcr");
  // The smallest file: just the codes of one bbc; everything else defaults.
  const RuleTable small = rule_table_from_json(
      json::parse(R"({"format": "psfc-rule-table", "version": 1,
                     "bbcs": [{"bbc": 3, "codes": {"lwall": [0,1,0,0,0], "rwall": [0,0,1,0,0], "goal": [0,0,0,0,0]}}]})"),
      "small.json");
  CHECK(small.memberships == Memberships{});
  CHECK(small.t_norm == TNorm::min);
  CHECK(small.bbcs[3].codes[3] == RuleCode{});
  CHECK(small.bbcs[2] == base.bbcs[2]);
  CHECK(small.from_file == std::array<bool, 8>{false, false, false, true, false, false, false, false});
}

TEST_CASE("JSON round trip is exact in memory and through a file", "[rule_table]") {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 20; ++i) {
    const RuleTable t = random_table(rng);
    const RuleTable back = rule_table_from_json(json::parse(to_json(t).dump()), "mem.json");
    REQUIRE(back == t);
    const fs::path path = scratch_dir() / ("round-trip-" + std::to_string(i) + ".json");
    save_rule_table(t, path);
    const RuleTable loaded = load_rule_table(path);
    REQUIRE(loaded == t);
    REQUIRE(loaded.memberships.d_front.b_m == t.memberships.d_front.b_m);  // bit for bit
  }
  // Saving writes every bbc, so a subset table comes back complete.
  RuleTable subset = rule_table_from_json(valid_table_json(), "t.json");
  const fs::path path = scratch_dir() / "subset.json";
  save_rule_table(subset, path);
  const RuleTable again = load_rule_table(path);
  CHECK(again.bbcs == subset.bbcs);
  CHECK(again.from_file == std::array<bool, 8>{true, true, true, true, true, true, true, true});
}

TEST_CASE("the saved text is readable: fixed orders and one code vector per line", "[rule_table]") {
  const std::string text = rule_table_text(sfcr());
  CHECK_THAT(text, Catch::StartsWith("{\n  \"format\": \"psfc-rule-table\",\n  \"version\": 1,"));
  CHECK_THAT(text, Catch::Contains("\"inputs\": [\"d_front\", \"d_left\", \"d_right\", \"d_goal\", \"delta_goal\"]"));
  CHECK_THAT(text, Catch::Contains("\"obs\": [1, 0, 0, 0, 0]"));
  CHECK_THAT(text, Catch::Contains("\"goal\": [-1, -1, -1, 0, 0]"));
  CHECK_THAT(text, Catch::Contains("\"d_front\": {\"a\": 0.8, \"b\": 1.2}"));
  // No temporary file is left behind by the atomic save.
  const fs::path dir = scratch_dir() / "atomic";
  fs::create_directories(dir);
  save_rule_table(sfcr(), dir / "t.json");
  save_rule_table(sfcr(), dir / "t.json");  // over an existing file
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);
  CHECK(load_rule_table(dir / "t.json") == [] { RuleTable t = sfcr(); t.from_file.fill(true); return t; }());
}

TEST_CASE("bad tables name the file and the JSON path and the fault", "[rule_table][bad-input]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_error(with([](json& j) { j["format"] = "psfc-rules"; }), "/format", "expected \"psfc-rule-table\"");
  expect_error(with([](json& j) { j.erase("format"); }), "", "missing required key \"format\"");
  expect_error(with([](json& j) { j["version"] = 2; }), "/version", "unsupported version 2");
  expect_error(with([](json& j) { j["version"] = "1"; }), "/version", "expected an integer");
  expect_error(with([](json& j) { j["version"] = 0; }), "/version", "unsupported version 0");
  expect_error(with([](json& j) { j["version"] = -1; }), "/version", "unsupported version -1");
  expect_error(with([](json& j) { j["bbcs"][0]["codes"]["obs"][2] = 2; }), "/bbcs/0/codes/obs/2",
               "expected a rule code -1, 0 or 1, got 2");
  expect_error(with([](json& j) { j["bbcs"][0]["codes"]["goal"][0] = -2; }), "/bbcs/0/codes/goal/0",
               "got -2");
  expect_error(with([](json& j) { j["bbcs"][0]["codes"]["goal"][1] = 1.0; }), "/bbcs/0/codes/goal/1",
               "got 1.0");
  expect_error(with([](json& j) { j["bbcs"][0]["codes"]["lwall"] = {0, 1, 0, 0}; }), "/bbcs/0/codes/lwall",
               "expected an array of 5 codes");
  expect_error(with([](json& j) { j["bbcs"][1]["codes"]["rwall"] = {0, 0, 1, 0, 0, 0}; }),
               "/bbcs/1/codes/rwall", "got an array of 6");
  expect_error(with([](json& j) { j["bbcs"][1]["codes"]["lwall"] = {0, 1, 0, 0, 0}; }), "/bbcs/1/codes/lwall",
               "bbc 5 does not activate lwall (it activates obs, rwall, goal)");
  expect_error(with([](json& j) { j["bbcs"][0]["codes"].erase("rwall"); }), "/bbcs/0/codes",
               "missing the codes of rwall: bbc 7 activates obs, lwall, rwall, goal");
  expect_error(with([](json& j) { j["bbcs"][0]["bbc"] = 8; }), "/bbcs/0/bbc", "expected an integer in [0, 7], got 8");
  expect_error(with([](json& j) { j["bbcs"][1]["bbc"] = -1; }), "/bbcs/1/bbc", "got -1");
  expect_error(with([](json& j) { j["bbcs"][1] = j["bbcs"][0]; }), "/bbcs/1/bbc",
               "bbc 7 is given twice (first at /bbcs/0)");
  expect_error(with([](json& j) { j["memberships"]["d_left"]["a"] = 0.8; }), "/memberships/d_left/b",
               "NEAR needs a < b");
  expect_error(with([](json& j) { j["memberships"]["d_goal"]["b"] = 0.5; }), "/memberships/d_goal/b",
               "NEAR needs a < b");
  expect_error(with([&](json& j) { j["memberships"]["d_front"]["a"] = nan; }), "/memberships/d_front/a",
               "expected a number >= 0");
  expect_error(with([](json& j) { j["memberships"]["d_right"]["a"] = -0.1; }), "/memberships/d_right/a",
               "expected a number >= 0, got -0.1");
  expect_error(with([](json& j) { j["memberships"]["delta_goal"]["c"] = 0.0; }), "/memberships/delta_goal/c",
               "expected a number in (0, 3.14");
  expect_error(with([](json& j) { j["memberships"]["delta_goal"]["c"] = 1e300; }), "/memberships/delta_goal/c",
               "got 1e+300");
  expect_error(with([](json& j) { j["bbc_threshold"] = 1.0; }), "/bbc_threshold", "expected a number in [0, 1)");
  expect_error(with([](json& j) { j["bbc_threshold"] = -0.5; }), "/bbc_threshold", "got -0.5");
  expect_error(with([](json& j) { j["t_norm"] = "max"; }), "/t_norm", "expected one of \"min\", \"product\"");
  expect_error(with([](json& j) { j["t_norm"] = 3; }), "/t_norm", "expected a string, got an integer");
  expect_error(with([](json& j) { j["base"] = "ffcr"; }), "/base", "unknown rule table \"ffcr\"");
  expect_error(with([](json& j) { j["inputs"] = {"d_left", "d_front", "d_right", "d_goal", "delta_goal"}; }),
               "/inputs", "fixed order");
  expect_error(with([](json& j) { j["behaviours"] = {"obs", "lwall", "rwall"}; }), "/behaviours", "fixed order");
  expect_error(with([](json& j) { j["bbcs"] = json::object(); }), "/bbcs", "expected an array, got an object");
  expect_error(with([](json& j) { j.erase("bbcs"); }), "", "missing required key \"bbcs\"");
  expect_error(with([](json& j) { j["bbcs"][0] = 7; }), "/bbcs/0", "expected an object, got an integer");
  expect_error(with([](json& j) { j["bbcs"][0]["codes"] = json::array(); }), "/bbcs/0/codes",
               "expected an object, got an array");
  expect_error(with([](json& j) { j["provenance"] = "me"; }), "/provenance", "expected an object, got a string");
  expect_error(with([](json& j) { j["name"] = 5; }), "/name", "expected a string");
  expect_error(json::array(), "", "expected an object, got an array");
  // Unknown keys anywhere: a typo must not pass.
  expect_error(with([](json& j) { j["tnorm"] = "min"; }), "/tnorm", "unknown key \"tnorm\"");
  expect_error(with([](json& j) { j["memberships"]["d_fornt"] = {{"a", 1}, {"b", 2}}; }), "/memberships/d_fornt",
               "unknown key");
  expect_error(with([](json& j) { j["memberships"]["d_goal"]["c"] = 1; }), "/memberships/d_goal/c", "unknown key");
  expect_error(with([](json& j) { j["bbcs"][0]["weight"] = 1; }), "/bbcs/0/weight", "unknown key \"weight\"");
  expect_error(with([](json& j) { j["bbcs"][0]["codes"]["gaol"] = {0, 0, 0, 0, 0}; }), "/bbcs/0/codes/gaol",
               "unknown key \"gaol\"");
}

TEST_CASE("file faults: missing file or a directory or bad JSON or duplicate keys", "[rule_table][bad-input]") {
  const fs::path missing = scratch_dir() / "no-such-table.json";
  CHECK_THROWS_WITH(load_rule_table(missing), missing.string() + ": (root): cannot read the file: it does not exist");
  CHECK_THROWS_WITH(load_rule_table(scratch_dir()), Catch::EndsWith("it is a directory"));
  const fs::path broken = scratch_dir() / "broken.json";
  write_text(broken, "{\n  \"format\": \"psfc-rule-table\",\n  \"version\": 1,\n  \"bbcs\": [ }\n");
  try {
    (void)load_rule_table(broken);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == broken.string());
    CHECK_THAT(e.message(), Catch::Contains("line 4, column"));
  }
  const fs::path twice = scratch_dir() / "twice.json";
  write_text(twice, R"({"format": "psfc-rule-table", "version": 1,
    "bbcs": [{"bbc": 0, "codes": {"goal": [0,0,0,0,0], "goal": [1,1,1,1,1]}}]})");
  CHECK_THROWS_WITH(load_rule_table(twice),
                    twice.string() + ": /bbcs/0/codes/goal: key \"goal\" is given twice in the same object");
  const fs::path bad_code = scratch_dir() / "bad-code.json";
  write_text(bad_code, R"({"format": "psfc-rule-table", "version": 1,
    "bbcs": [{"bbc": 2, "codes": {"lwall": [0,1,0,0,0], "goal": [0,0,3,0,0]}}]})");
  CHECK_THROWS_WITH(load_rule_table(bad_code),
                    bad_code.string() + ": /bbcs/0/codes/goal/2: expected a rule code -1, 0 or 1, got 3");
}
