// psfc-baseline rules, run tiny through its command line: bbc0 (5 codes) on a small field,
// the exhaustive optimum checked against a brute-force loop over the evaluator, the JSON shape,
// --optimum round trip and hash check, and exit status 2 for misuse.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "psfc/cdb/behaviours.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/field.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;
using psfc::test::fresh_dir;
using psfc::test::run_tool;
using psfc::test::write_text;

namespace {

// A 6 m × 6 m room, the target across the middle: the robot crosses free space (bbc0).
constexpr const char* kField = R"({"format": "psfc-field", "version": 1, "name": "tiny",
  "size": [6.0, 6.0], "walls": [], "obstacles": [], "start": [1.5, 1.5, 0.3],
  "targets": [[4.5, 4.2]], "time_limit_s": 12, "situations": [0]})";

// The base: SFCR with bbc0's goal rule all zeros (weight 0: the robot stands still), so the
// base is far from the optimum and the methods have to find it.
psfc::cdb::RuleTable still_base() {
  psfc::cdb::RuleTable t = psfc::cdb::sfcr();
  t.name = "still";
  t.bbcs[0].codes[static_cast<std::size_t>(psfc::cdb::Behaviour::goal)] = {0, 0, 0, 0, 0};
  return t;
}

std::string experiment(double c1, int bbc = 0) {
  return R"({"format": "psfc-experiment", "version": 1, "name": "tiny-rules", "bbc": )" + std::to_string(bbc) +
         R"(, "base": "still.json", "fields": ["tiny-field.json"], "weights": {"c1": )" + std::to_string(c1) +
         R"(, "c2": 1, "c3": 2, "c4": 0}, "swarm": {"swarm_size": 6, "max_iterations": 10}, "protect": {"penalty": 0},
         "seed": 1, "output": {"table": "t.json", "log": "t.csv"}})";
}

fs::path setup(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  write_text(dir / "tiny-field.json", kField);
  write_text(dir / "tiny.json", experiment(1.0));
  psfc::cdb::save_rule_table(still_base(), dir / "still.json");
  return dir;
}

psfc::test::Run rules(const fs::path& dir, const std::string& arguments) {
  return run_tool("cd " + dir.string() + " && " + std::string(PSFC_BASELINE_EXE), "rules " + arguments, dir);
}

}  // namespace

TEST_CASE("rules --exhaustive: the optimum of all 3^5 vectors agrees with a brute-force loop") {
  const fs::path dir = setup("rules-exhaustive");
  const auto r = rules(dir, "tiny.json --exhaustive --budget 40 --seeds 2 --methods default pso:spso2011:ring "
                            "GN_DIRECT_L GN_ESCH random --json --threads 2");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);

  // The brute force: every vector through the evaluator (penalty 0: the objective is the sum).
  const auto world = std::make_shared<const psfc::eval::World>(psfc::eval::load_world(dir / "tiny-field.json"));
  const psfc::eval::BatchEvaluator evaluator({world}, still_base(), 0, psfc::eval::Weights{1, 1, 2, 0});
  Eigen::MatrixXd all(243, 5);
  for (int k = 0; k < 243; ++k)
    for (int d = 0, rest = k; d < 5; ++d, rest /= 3) all(k, 4 - d) = rest % 3 - 1;  // first code slowest
  Eigen::VectorXd f(243);
  evaluator(all, f);
  const double best = f.minCoeff();
  int count = 0, first = -1;
  for (int k = 0; k < 243; ++k)
    if (f(k) == best) {
      ++count;
      if (first < 0) first = k;
    }

  REQUIRE(j.contains("optimum"));
  CHECK(j["optimum"]["fitness"].get<double>() == best);
  CHECK(j["optimum"]["count"].get<int>() == count);
  CHECK(j["optimum"]["evaluated"].get<int>() == 243);
  REQUIRE(j["optimum"]["codes"].size() == 5);
  for (int d = 0; d < 5; ++d) CHECK(j["optimum"]["codes"][d].get<int>() == static_cast<int>(all(first, d)));
  CHECK(j["optimum"]["rules"].size() == 1);  // bbc0: goal only
  CHECK(j["experiment_hash"].get<std::string>().rfind("sha256:", 0) == 0);
  CHECK(j["budget"] == 40);
  CHECK(j["memo"] == true);
  CHECK(j["objective_evaluations"] == 243);  // the methods cost lookups only
  CHECK(j["base_fitness"].get<double>() > best);  // standing still is worse than the optimum
  CHECK(count < 243);
  bool some_success = false;

  REQUIRE(j["methods"].size() == 5);
  std::set<std::string> names;
  for (const auto& m : j["methods"]) {
    names.insert(m["method"].get<std::string>());
    for (const char* key : {"method", "median", "best", "success_rate", "median_evals_to_optimum"})
      CHECK(m.contains(key));
    CHECK(m["best"].get<double>() >= best);
    CHECK(m["median"].get<double>() >= m["best"].get<double>());
    CHECK(m["median"].get<double>() <= j["base_fitness"].get<double>());  // the base is evaluated first
    REQUIRE(m["runs"].size() == 2);
    std::size_t reached = 0;
    for (const auto& run : m["runs"]) {
      CHECK(run["evaluations"].get<int>() <= 40);
      if (!run["evals_to_optimum"].is_null()) {
        ++reached;
        CHECK(run["best"].get<double>() == best);
        CHECK(run["evals_to_optimum"].get<int>() <= run["evaluations"].get<int>());
      }
    }
    CHECK(m["success_rate"].get<double>() == static_cast<double>(reached) / 2.0);
    CHECK(m["median_evals_to_optimum"].is_null() == (reached == 0));
    some_success = some_success || reached > 0;
  }
  CHECK(some_success);
  CHECK(names == std::set<std::string>{"default", "pso:spso2011:ring", "GN_DIRECT_L", "GN_ESCH", "random"});

  SECTION("--optimum takes a committed result; another experiment's is refused") {
    write_text(dir / "optimum.json", r.out);
    const auto again = rules(dir, "tiny.json --optimum optimum.json --budget 243 --seeds 1 --methods random --json");
    INFO(again.err);
    REQUIRE(again.status == 0);
    const auto k = nlohmann::json::parse(again.out);
    CHECK(k["optimum"]["fitness"].get<double>() == best);
    CHECK(k["methods"][0]["success_rate"].get<double>() == 1.0);  // random with the whole space
    write_text(dir / "other.json", experiment(2.0));
    const auto other = rules(dir, "other.json --optimum optimum.json --seeds 1 --methods random");
    CHECK(other.status == 2);
    CHECK(other.err.find("optimum.json: /experiment_hash") != std::string::npos);
    write_text(dir / "broken.json", R"({"experiment_hash": 3})");
    CHECK(rules(dir, "tiny.json --optimum broken.json --seeds 1").status == 2);
  }
}

TEST_CASE("rules without an optimum: success rates are null, the text report names every method") {
  const fs::path dir = setup("rules-plain");
  const auto j = rules(dir, "tiny.json --budget 30 --seeds 1 --methods default GN_ISRES --json");
  REQUIRE(j.status == 0);
  const auto out = nlohmann::json::parse(j.out);
  CHECK_FALSE(out.contains("optimum"));
  for (const auto& m : out["methods"]) {
    CHECK(m["success_rate"].is_null());
    CHECK(m["median_evals_to_optimum"].is_null());
  }
  const auto text = rules(dir, "tiny.json --budget 30 --seeds 1 --methods default GN_ISRES");
  REQUIRE(text.status == 0);
  CHECK(text.out.find("| default |") != std::string::npos);
  CHECK(text.out.find("| GN_ISRES |") != std::string::npos);
  CHECK(text.out.find("n/a") != std::string::npos);
}

TEST_CASE("rules: the same results for one thread and two") {
  const fs::path dir = setup("rules-threads");
  const std::string run = "tiny.json --exhaustive --budget 30 --seeds 2 --methods default GN_CRS2_LM random --json";
  const auto one = rules(dir, run + " --threads 1"), two = rules(dir, run + " --threads 2");
  REQUIRE(one.status == 0);
  REQUIRE(two.status == 0);
  const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  CHECK(a["methods"] == b["methods"]);
  auto oa = a["optimum"], ob = b["optimum"];
  oa.erase("seconds");
  ob.erase("seconds");
  CHECK(oa == ob);
}

TEST_CASE("rules: misuse and bad input exit with status 2 and say why") {
  const fs::path dir = setup("rules-misuse");
  write_text(dir / "staged.json", R"({"format": "psfc-experiment", "version": 1, "name": "staged",
      "stages": ["tiny.json"], "seed": 1, "output": {"table": "s.json", "log": "s.csv"}})");
  const auto staged = rules(dir, "staged.json --seeds 1");
  CHECK(staged.status == 2);
  CHECK(staged.err.find("staged") != std::string::npos);

  write_text(dir / "big.json", experiment(1.0, 7));
  const auto big = rules(dir, "big.json --exhaustive");
  CHECK(big.status == 2);
  CHECK(big.err.find("3^20 = 3486784401 evaluations") != std::string::npos);

  write_text(dir / "bad.json", R"({"format": "psfc-experiment", "version": 1, "name": "bad", "bbc": 9})");
  const auto bad = rules(dir, "bad.json");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("bad.json") != std::string::npos);

  for (const char* misuse : {"tiny.json --budget 0", "tiny.json --methods nosuch", "--seeds 1", "tiny.json --what",
                             "tiny.json --exhaustive --optimum tiny.json"}) {
    INFO(misuse);
    const auto m = rules(dir, misuse);
    CHECK(m.status == 2);
    CHECK(m.err.find("usage: psfc-baseline") != std::string::npos);
  }
}
