// Regression tests for what the fuzzers found (tests/fuzz, issue 7): each input that crashed or
// escaped a loader's documented error type, reduced to its essence, with the error the loader
// must give now (an InputError naming the file and the JSON path of the fault).
#include <catch2/catch.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "psfc/run/checkpoint.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/run/experiment.hpp"

namespace cdb = psfc::cdb;
namespace io = psfc::io;

namespace {
// The JSON path of the InputError `parse` throws; fails the test when it throws nothing or
// anything else.
template <class Parse>
std::string input_error_path(Parse&& parse) {
  try {
    parse();
  } catch (const io::InputError& error) {
    CHECK(error.file() == "finding.json");
    return error.json_path();
  }
  FAIL("no InputError");
  return "";
}
}  // namespace

// fuzz-checkpoint, crash-5899a611 (minimised by libFuzzer to the 5 bytes "8E820"): nlohmann's
// parser rejects a number beyond the double range with out_of_range.406, not parse_error, and
// it escaped every loader as a plain std::exception (the tools exited 1, naming no file).
TEST_CASE("a number too large for a double is an InputError at its JSON path", "[fuzz][json]") {
  CHECK(input_error_path([] { (void)io::parse_json_text("8E820", "finding.json"); }) == "");
  CHECK(input_error_path([] { (void)io::parse_json_text(R"({"a": [1, -1e400]})", "finding.json"); }) == "/a/1");
  CHECK(input_error_path([] { (void)io::parse_json_text(R"({"a": {"b~/": 2e999}})", "finding.json"); }) ==
        "/a/b~0~1");
  // The message says what was expected.
  try {
    (void)io::parse_json_text(R"({"time_limit_s": 1e400})", "finding.json");
    FAIL("no InputError");
  } catch (const io::InputError& error) {
    CHECK(std::string(error.what()).find("finding.json: /time_limit_s: expected a finite number") == 0);
  }
  // Large but finite numbers still load.
  CHECK(io::parse_json_text("1e308", "finding.json").get<double>() == 1e308);
}

// fuzz-checkpoint, crash-485a401f (tests/fuzz/findings/checkpoint/fuzz-485a401f.json): a
// checkpoint of the second stage whose finished stage's summary lacked "evaluations" (renamed
// by the mutator). checkpoint_from_json accepted it, and psfc-optimize's resume then failed
// with json out_of_range.403 "key 'evaluations' not found" (exit 1, no file, no path).
// A finished stage's summary as the run writes it, with its counters 12 and 3.
nlohmann::json complete_summary() {
  psfc::run::StageSummary s;
  s.name = "s4";
  s.file = "s4.json";
  s.coding = psfc::cdb::RuleCoding::single(4);
  s.rules = {psfc::cdb::sfcr().bbcs[4]};
  s.evaluations = 12;
  s.cache_hits = 3;
  s.stop_reason = psfc::pso::StopReason::max_iterations;
  return psfc::run::to_json(s);
}

TEST_CASE("a checkpoint's finished-stage summaries must carry their counters", "[fuzz][checkpoint]") {
  const psfc::run::Experiment e =
      psfc::run::load_experiment(PSFC_SOURCE_DIR "/tests/fuzz/checkpoint-experiment/staged.json");
  REQUIRE(e.stages.size() == 2);
  nlohmann::json good = {{"format", "psfc-checkpoint"},
                         {"version", 1},
                         {"experiment", "staged.json"},
                         {"experiment_hash", e.hash},
                         {"stage", 1},
                         {"swarm", nullptr},
                         {"table", cdb::to_json(e.base_table)},
                         {"stages_done", nlohmann::json::array({complete_summary()})},
                         {"log", "stage,bbc\n"},
                         {"elapsed_s", 0.25}};
  REQUIRE(psfc::run::checkpoint_from_json(good, "finding.json", e).stages_done.size() == 1);

  const auto path_of = [&](const nlohmann::json& summary) {
    nlohmann::json bad = good;
    bad["stages_done"][0] = summary;
    return input_error_path([&] { (void)psfc::run::checkpoint_from_json(bad, "finding.json", e); });
  };
  CHECK(path_of({{"codesations", 12}, {"cache_hits", 3}}) == "/stages_done/0");  // missing: at the object, as JsonObjectReader does
  CHECK(path_of({{"evaluations", 12}}) == "/stages_done/0");
  CHECK(path_of({{"evaluations", -1}, {"cache_hits", 3}}) == "/stages_done/0/evaluations");
  CHECK(path_of({{"evaluations", 12}, {"cache_hits", "3"}}) == "/stages_done/0/cache_hits");
  CHECK(path_of({{"evaluations", 1.5}, {"cache_hits", 3}}) == "/stages_done/0/evaluations");
  CHECK(path_of(7) == "/stages_done/0");
}
