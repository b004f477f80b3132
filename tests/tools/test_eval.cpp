// psfc-eval, run small through its command line: the table and --json outputs, the weights,
// the pictures, bad input.
#include <catch2/catch.hpp>

#include <cairo.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_tool.hpp"

namespace fs = std::filesystem;
using psfc::test::fresh_dir;
using psfc::test::run_tool;
using psfc::test::slurp;
using psfc::test::write_text;

namespace {
const fs::path kFields = fs::path(PSFC_SOURCE_DIR) / "experiments" / "fields";
std::string field(const std::string& name) { return (kFields / (name + ".json")).string(); }
const std::string kExe = PSFC_EVAL_EXE;

// [begin, end) of each blank-separated word of a line.
std::vector<std::pair<std::size_t, std::size_t>> word_spans(const std::string& line) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  std::size_t at = 0;
  while ((at = line.find_first_not_of(' ', at)) != std::string::npos) {
    const std::size_t end = std::min(line.find(' ', at), line.size());
    spans.emplace_back(at, end);
    at = end;
  }
  return spans;
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}
}  // namespace

TEST_CASE("json output is one object with a fields list and the total") {
  const fs::path dir = fresh_dir("eval-json");
  const auto r = run_tool(kExe, "sfcr " + field("field01") + " " + field("field10") + " --json", dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["fields"].size() == 2);
  double total = 0.0;
  for (const auto& f : j["fields"]) {
    for (const char* key : {"field", "fitness", "time", "way", "coll", "wall", "reached"}) CHECK(f.contains(key));
    // Eq. 5 with the default weights 1, 1, 1, 1.
    CHECK(f["fitness"].get<double>() ==
          Approx(f["time"].get<double>() + f["way"].get<double>() + f["coll"].get<double>() + f["wall"].get<double>()));
    total += f["fitness"].get<double>();
  }
  CHECK(j["fields"][0]["field"] == "field01");
  // Free space: SFCR reaches the target without touching anything.
  CHECK(j["fields"][0]["reached"] == true);
  CHECK(j["fields"][0]["coll"] == 0);
  CHECK(j["fields"][0]["way"] == 0);
  CHECK(j["fields"][0]["time"].get<double>() > 0.0);
  CHECK(j["fields"][0]["time"].get<double>() < 1.0);
  CHECK(j["total"].get<double>() == Approx(total).epsilon(1e-14));

  // --weights scales the terms: only c1 = 2 gives twice the time term.
  const auto w = run_tool(kExe, "sfcr " + field("field10") + " --json --weights 2,0,0,0", dir);
  REQUIRE(w.status == 0);
  const auto jw = nlohmann::json::parse(w.out);
  CHECK(jw["fields"][0]["fitness"].get<double>() == 2.0 * jw["fields"][0]["time"].get<double>());
  CHECK(jw["fields"][0]["time"] == j["fields"][1]["time"]);
}

TEST_CASE("the text table lists every field and the total and --experiment supplies fields and weights") {
  const fs::path dir = fresh_dir("eval-table");
  const fs::path experiment = fs::path(PSFC_SOURCE_DIR) / "experiments" / "bbc7.json";
  const auto r = run_tool(kExe, "sfcr --experiment " + experiment.string(), dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  for (const char* name : {"field04", "field05", "field06", "field09", "field10", "field11", "field14", "total"}) {
    CHECK(r.out.find(name) != std::string::npos);
  }
  CHECK(r.out.find("field01") == std::string::npos);
}

TEST_CASE("the text table's columns line up when a field's name is longer than the others") {
  const fs::path dir = fresh_dir("eval-long-name");
  const std::string long_name = "h06-narrow-corridor";
  // A straight corridor 1.2 m wide: SFCR drives it end to end.
  write_text(dir / "corridor.json", R"({"name": ")" + long_name + R"(", "start": [1, 5, 0], "targets": [[9, 5]],
      "walls": [[0, 4.4, 10, 4.4], [0, 5.6, 10, 5.6]]})");
  const auto r = run_tool(kExe, "sfcr " + field("field01") + " " + (dir / "corridor.json").string() + " " + field("field10"), dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  INFO(r.out);
  std::vector<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // The title, the header, one row per field, the total.
  REQUIRE(lines.size() == 6);
  const std::vector<std::string> rows(lines.begin() + 1, lines.begin() + 5);
  CHECK(rows[0].rfind("field ", 0) == 0);
  CHECK(rows[1].rfind("field01 ", 0) == 0);
  CHECK(rows[2].rfind(long_name + " ", 0) == 0);
  CHECK(rows[3].rfind("field10 ", 0) == 0);
  CHECK(lines[5].rfind("total ", 0) == 0);

  // Numbers are right-aligned: fitness, time, way, coll and wall end where their headers end;
  // "reached" is left-aligned, so its values start where it starts.
  const auto header = word_spans(rows[0]);
  REQUIRE(header.size() == 7);
  CHECK(header[1].first > long_name.size());
  for (const std::string& row : rows) {
    INFO(row);
    const auto words = word_spans(row);
    REQUIRE(words.size() == 7);
    CHECK(words[0].first == 0);
    for (std::size_t c = 1; c <= 5; ++c) CHECK(words[c].second == header[c].second);
    CHECK(words[6].first == header[6].first);
  }
  const auto total = word_spans(lines[5]);
  REQUIRE(total.size() == 2);
  CHECK(total[1].second == header[1].second);
}

TEST_CASE("pictures: psfc-eval writes two real PNGs per field of the expected size with a trajectory drawn") {
  const fs::path dir = fresh_dir("eval-pictures");
  const auto r = run_tool(kExe, "sfcr " + field("field06") + " --pictures " + (dir / "pics").string(), dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  struct Expect {
    std::string file;
    std::uint32_t width, height;
  };
  for (const Expect& e : {Expect{"field06-path.png", 860, 700}, Expect{"field06-weights.png", 960, 590}}) {
    INFO(e.file);
    const std::string png = slurp(dir / "pics" / e.file);
    REQUIRE(png.size() > 24);
    CHECK(png.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
    CHECK(png.substr(12, 4) == "IHDR");
    CHECK(be32(png, 16) == e.width);
    CHECK(be32(png, 20) == e.height);
    // Decoded again, it is not blank: many pixels are neither white nor grey (the coloured
    // trajectory or weight curves).
    cairo_surface_t* s = cairo_image_surface_create_from_png((dir / "pics" / e.file).c_str());
    REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    int coloured = 0;
    for (int y = 0; y < cairo_image_surface_get_height(s); ++y) {
      for (int x = 0; x < cairo_image_surface_get_width(s); ++x) {
        const unsigned char* px = data + y * stride + 4 * x;  // B, G, R, X
        const int spread = std::max({px[0], px[1], px[2]}) - std::min({px[0], px[1], px[2]});
        if (spread > 60) ++coloured;
      }
    }
    cairo_surface_destroy(s);
    CHECK(coloured > 300);
  }
}

TEST_CASE("bad input and misuse exit with status 2") {
  const fs::path dir = fresh_dir("eval-bad");
  write_text(dir / "bad-table.json", R"({"format": "psfc-rule-table", "version": 1, "t_norm": "max"})");
  const auto bad_table = run_tool(kExe, (dir / "bad-table.json").string() + " " + field("field01"), dir);
  CHECK(bad_table.status == 2);
  CHECK(bad_table.err.find("bad-table.json") != std::string::npos);
  CHECK(bad_table.err.find("/t_norm") != std::string::npos);
  const auto no_fields = run_tool(kExe, "sfcr", dir);
  CHECK(no_fields.status == 2);
  CHECK(no_fields.err.find("usage: psfc-eval") != std::string::npos);
  const auto bad_weights = run_tool(kExe, "sfcr " + field("field01") + " --weights 1,2", dir);
  CHECK(bad_weights.status == 2);
  CHECK(bad_weights.err.find("usage: psfc-eval") != std::string::npos);
  const auto missing = run_tool(kExe, "nosuch.json " + field("field01"), dir);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("nosuch.json") != std::string::npos);
}

// Not built under AddressSanitizer: its shadow memory alone reserves far more address space
// than the limit this test sets (Catch2 v2 has no SKIP, so the case is left out, not faked).
#if !defined(__SANITIZE_ADDRESS__)
TEST_CASE("a field too large for the memory at hand: status 2 and one line naming the file") {
  // 1 x 1 km, within the loader's limits, needs about 45 MB of geometry; 80 MB of address
  // space in all is not enough for that beside the program itself.
  const fs::path dir = fresh_dir("eval-memory");
  write_text(dir / "hall.json",
             R"({"name": "hall", "size": [1000, 1000], "start": [500, 500, 0], "targets": [[510, 500]]})");
  const std::string hall = (dir / "hall.json").string();
  const auto r = run_tool("ulimit -v 80000; " + kExe, "sfcr " + hall, dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Matchers::StartsWith("psfc-eval: " + hall + ": (root): out of memory"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());
}
#endif

TEST_CASE("the trace option writes one CSV per field, a row per simulated step") {
  const fs::path dir = fresh_dir("eval-trace");
  const auto r = run_tool(kExe, "sfcr " + field("field01") + " " + field("field06") + " --trace " + (dir / "trace").string(), dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  for (const char* name : {"field01", "field06"}) {
    const std::string csv = slurp(dir / "trace" / (std::string(name) + ".csv"));
    REQUIRE_FALSE(csv.empty());
    CHECK(csv.rfind("t_s,x_m,y_m,theta_rad,v_mps,omega_radps,bbc,", 0) == 0);
    const auto lines = std::count(csv.begin(), csv.end(), '\n');
    CHECK(lines > 10);
    // Every line has the header's 34 columns.
    std::size_t start = 0;
    while (start < csv.size()) {
      const std::size_t end = csv.find('\n', start);
      CHECK(std::count(csv.begin() + static_cast<std::ptrdiff_t>(start), csv.begin() + static_cast<std::ptrdiff_t>(end), ',') == 33);
      start = end + 1;
    }
  }
}

TEST_CASE("psfc-eval --set judges a table on an experiment's named set, with its weights") {
  const fs::path dir = fresh_dir("eval-set");
  write_text(dir / "e.json", R"({"name": "e", "bbc": 0, "fields": [")" + field("field01") +
                                 R"("], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "output": {"table": "t.json", "log": "l.csv"},
      "sets": {"test": {"fields": [{"generate": {"family": "pillars"}, "seed": 2, "count": 3}, ")" + field("field02") +
                                 R"("], "weights": {"c1": 2, "c2": 1, "c3": 1, "c4": 1}}}})");
  const auto r = run_tool(kExe, "sfcr --experiment " + (dir / "e.json").string() + " --set test --json", dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["fields"].size() == 4);
  CHECK(j["fields"][0]["file"] == "generated:pillars-s2-0000");
  CHECK(j["fields"][3]["field"] == "field02");
  CHECK(j["weights"]["c1"] == 2.0);
  CHECK(j["fields"][0]["targets"] == 1);
  // Noise changes the runs, and the same seed gives the same numbers.
  const auto noisy = run_tool(kExe, "sfcr --experiment " + (dir / "e.json").string() + " --set test --json --noise 0.05 --noise-seed 4", dir);
  const auto again = run_tool(kExe, "sfcr --experiment " + (dir / "e.json").string() + " --set test --json --noise 0.05 --noise-seed 4", dir);
  REQUIRE(noisy.status == 0);
  CHECK(noisy.out == again.out);
  CHECK(noisy.out != r.out);
  const auto unknown = run_tool(kExe, "sfcr --experiment " + (dir / "e.json").string() + " --set nope", dir);
  CHECK(unknown.status == 2);
  CHECK(unknown.err.find("no set \"nope\" (its sets: \"test\")") != std::string::npos);
}

TEST_CASE("a table's tuned behaviour parameters drive psfc-eval, and --fll exports them as fuzzylite engines") {
  const fs::path dir = fresh_dir("eval-tuned");
  write_text(dir / "tuned.json", R"({"format": "psfc-rule-table", "version": 1, "name": "tuned", "bbcs": [],
      "behaviour_parameters": {"goal": {"near_full_m": 0.45, "v_near_ahead_mps": 0.3}}})");
  const auto tuned = run_tool(kExe, (dir / "tuned.json").string() + " " + field("field02") + " " + field("field06") + " --json --fll " + (dir / "fll").string(), dir);
  INFO(tuned.err);
  REQUIRE(tuned.status == 0);
  const auto plain = run_tool(kExe, "sfcr " + field("field02") + " " + field("field06") + " --json", dir);
  REQUIRE(plain.status == 0);
  CHECK(nlohmann::json::parse(tuned.out)["total"] != nlohmann::json::parse(plain.out)["total"]);
  for (const char* b : {"obs", "lwall", "rwall", "goal"}) CHECK(fs::file_size(dir / "fll" / (std::string(b) + ".fll")) > 100);
  CHECK_THAT(slurp(dir / "fll" / "goal.fll"), Catch::Contains("term: near Trapezoid -inf -inf 0.45 1"));
  // Without fields, --fll only exports; the default behaviours for a table without parameters.
  const auto defaults = run_tool(kExe, "sfcr --fll " + (dir / "default").string(), dir);
  REQUIRE(defaults.status == 0);
  CHECK_THAT(defaults.out, Catch::Contains("the default behaviours"));
  CHECK_THAT(slurp(dir / "default" / "goal.fll"), Catch::Contains("term: near Trapezoid -inf -inf 0.3 1"));
}
