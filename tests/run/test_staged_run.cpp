// The staged run in-process: a run stopped after any iteration and resumed from its checkpoint
// (through its JSON text, as a file would carry it) ends with the same table and log bytes as
// one that was never stopped; stop requests; typed stage summaries.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "psfc/cdb/rule_table.hpp"
#include "psfc/run/checkpoint.hpp"
#include "psfc/run/experiment.hpp"
#include "run_support.hpp"
#include "psfc/eval/generator.hpp"
#include "psfc/pso/options_json.hpp"
#include "psfc/run/staged_run.hpp"

#include <tuple>

namespace fs = std::filesystem;
using namespace psfc;

namespace {

using test::fresh_dir;
using test::kFields;
using test::write_text;

std::string stage_file(int bbc, const std::string& field, int iterations) {
  return R"({"format": "psfc-experiment", "version": 1, "name": "s)" + std::to_string(bbc) + R"(", "bbc": )" +
         std::to_string(bbc) + R"(, "fields": [")" + (kFields / field).string() +
         R"("], "weights": {"c1": 1, "c2": 1, "c3": 2, "c4": 2}, "swarm": {"swarm_size": 6, "max_iterations": )" +
         std::to_string(iterations) + R"(, "local_search_stall": 2, "mutation_probability": 0.1, "mutation_centre": "personal_best"},
         "output": {"table": "unused.json", "log": "unused.csv"}})";
}

// Two stages (bbc4 on field07, then bbc7 on field04), judged on both fields.
run::Experiment staged_experiment(const fs::path& dir) {
  write_text(dir / "s4.json", stage_file(4, "field07.json", 5));
  write_text(dir / "s7.json", stage_file(7, "field04.json", 6));
  write_text(dir / "staged.json", R"({"format": "psfc-experiment", "version": 1, "name": "staged",
      "stages": ["s4.json", "s7.json"], "seed": 5,
      "evaluation": {"fields": [")" + (kFields / "field04.json").string() + R"(", ")" + (kFields / "field07.json").string() +
                                        R"("], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}},
      "output": {"table": ")" + (dir / "out" / "table.json").string() + R"(", "log": "log.csv"}})");
  return run::load_experiment(dir / "staged.json");
}

// The table's bytes as save_rule_table writes them.
std::string table_text(const cdb::RuleTable& t) { return cdb::rule_table_text(t); }

}  // namespace

TEST_CASE("a run stopped after any iteration and resumed from its checkpoint ends with the same bytes", "[run]") {
  const fs::path dir = fresh_dir("resume");
  const run::Experiment e = staged_experiment(dir);
  run::StagedRun whole(e);
  std::size_t iterations = 0;
  while (!whole.done()) {
    whole.step();
    ++iterations;
  }
  CHECK(iterations == 11);
  const std::string table = table_text(whole.result()), log = whole.log();

  for (std::size_t after = 1; after < iterations; ++after) {  // mid-stage, at the stage's end, in stage 2
    INFO("stopped after " << after << " iterations");
    run::StagedRun first(e);
    for (std::size_t k = 0; k < after; ++k) first.step();
    REQUIRE_FALSE(first.done());
    // Through the file form, as psfc-optimize --resume reads it.
    const std::string text = run::to_json(first.checkpoint(), e).dump();
    const run::Checkpoint checkpoint = run::checkpoint_from_json(nlohmann::json::parse(text), "cp.json", e);
    CHECK(checkpoint.stage == (after < 5 ? 0u : 1u));
    CHECK(checkpoint.swarm.is_null() == (after == 5));  // stage 1 just ended: stage 2 starts fresh
    run::StagedRun resumed(e, checkpoint);
    while (!resumed.done()) resumed.step();
    CHECK(resumed.log() == log);
    CHECK(table_text(resumed.result()) == table);
  }
}

TEST_CASE("a stop request ends run() after the iteration in progress, and the run continues from there", "[run]") {
  const fs::path dir = fresh_dir("stop");
  const run::Experiment e = staged_experiment(dir);
  run::StagedRun reference(e);
  CHECK(reference.run());
  run::StagedRun staged(e);
  std::size_t seen = 0;
  const bool done = staged.run([&](const run::StepReport& r) {
    ++seen;
    CHECK(r.iterations_done == seen);
    CHECK(r.iterations_total == 11);
    if (seen == 3) staged.request_stop();
    return true;
  });
  CHECK_FALSE(done);
  CHECK(seen == 3);
  CHECK(staged.stop_requested());
  CHECK_THROWS_AS(staged.result(), std::logic_error);
  // An observer that returns false stops it too; stepping on reaches the same end.
  run::StagedRun observed(e);
  CHECK_FALSE(observed.run([](const run::StepReport& r) { return r.iterations_done < 7; }));
  while (!observed.done()) observed.step();
  CHECK(observed.log() == reference.log());
  CHECK(table_text(observed.result()) == table_text(reference.result()));
  CHECK_THROWS_AS(observed.step(), std::logic_error);
  CHECK_THROWS_AS((void)observed.checkpoint(), std::logic_error);
}

TEST_CASE("stage summaries are typed and agree with the table and its provenance", "[run]") {
  const fs::path dir = fresh_dir("summaries");
  const run::Experiment e = staged_experiment(dir);
  run::StagedRun staged(e);
  REQUIRE(staged.run());
  const auto& done = staged.stages_done();
  REQUIRE(done.size() == 2);
  CHECK(done[0].coding == cdb::RuleCoding::single(4));
  CHECK(done[1].coding == cdb::RuleCoding::single(7));
  CHECK(done[0].seed == 5);
  CHECK(done[1].seed == 6);
  CHECK(done[0].fields.size() == 1);
  CHECK(done[0].fields[0].field == "field07");
  CHECK(done[0].iterations == 5);
  // The table holds each stage's codes; the provenance lists the summaries in their JSON form.
  const cdb::RuleTable& table = staged.result();
  CHECK(table.bbcs[4] == done[0].rules.at(0));
  CHECK(table.bbcs[7] == done[1].rules.at(0));
  CHECK(table.provenance["stages"][1] == run::to_json(done[1]));
  CHECK(table.provenance["evaluations"] == done[0].evaluations + done[1].evaluations);
  CHECK(staged.evaluations() == done[0].evaluations + done[1].evaluations);
  // Paths are relative to the table's folder (out/), so a results folder can move.
  CHECK(done[0].file == "../s4.json");
  // The JSON form reads back to the same summary.
  const run::StageSummary back = run::stage_summary_from_json(run::to_json(done[1]), "x.json", "/s");
  CHECK(run::to_json(back) == run::to_json(done[1]));
}

TEST_CASE("an experiment without \"format\" and \"version\" reads as the current version, as a field does", "[run][experiment]") {
  const fs::path dir = fresh_dir("format");
  const std::string body = R"("name": "m", "bbc": 0, "fields": [")" + (kFields / "field01.json").string() +
                           R"("], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "output": {"table": "t.json", "log": "l.csv"})";
  write_text(dir / "minimal.json", "{" + body + "}");
  write_text(dir / "explicit.json", R"({"format": "psfc-experiment", "version": 1, )" + body + "}");
  const run::Experiment minimal = run::load_experiment(dir / "minimal.json");
  CHECK(minimal.hash == run::load_experiment(dir / "explicit.json").hash);
  write_text(dir / "future.json", R"({"version": 2, )" + body + "}");
  CHECK_THROWS_WITH(run::load_experiment(dir / "future.json"), Catch::Contains("/version"));
  write_text(dir / "other.json", R"({"format": "psfc-field", )" + body + "}");
  CHECK_THROWS_WITH(run::load_experiment(dir / "other.json"), Catch::Contains("/format: expected \"psfc-experiment\""));
}

TEST_CASE("every libpso option can be set from a stage's swarm block, and the stage sets its seed and base itself", "[run][experiment]") {
  const fs::path dir = fresh_dir("options");
  // Each option at a value that is not the stage default (the JSON of libpso names them all).
  pso::Options wanted = run::stage_swarm_defaults();
  wanted.swarm_size = 7;
  wanted.velocity = pso::VelocityRule::comprehensive_learning;
  wanted.inertia = pso::InertiaSchedule::linear;
  wanted.inertia_start = 0.85;
  wanted.inertia_end = 0.35;
  wanted.sigmoid_n = 0.5;
  wanted.cognitive = 1.25;
  wanted.social = 0.75;
  wanted.refresh_gap = 4;
  wanted.learning_probability_min = 0.1;
  wanted.learning_probability_max = 0.6;
  wanted.topology = pso::Topology::von_neumann;
  wanted.informants = 2;
  wanted.velocity_clamp = 0.3;
  wanted.bounds = pso::BoundHandling::reflect;
  wanted.stopping.max_iterations = 9;
  wanted.stopping.max_evaluations = 500;
  wanted.stopping.target_fitness = 0.5;
  wanted.stopping.stall_iterations = 3;
  wanted.stopping.wall_time_s = 60.0;
  wanted.mutation_probability = 0.02;
  wanted.mutation_centre = pso::MutationCentre::personal_best;
  wanted.local_search_stall = 2;
  wanted.cache = false;
  nlohmann::json block = pso::to_json(wanted);
  block.erase("seed");
  block.erase("initial_positions");
  block["seed_base"] = false;
  const std::string head = R"({"name": "o", "bbc": 3, "fields": [")" + (kFields / "field01.json").string() +
                           R"("], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "seed": 21, "output": {"table": "t.json", "log": "l.csv"}, "swarm": )";
  write_text(dir / "all.json", head + block.dump() + "}");
  const run::Experiment e = run::load_experiment(dir / "all.json");
  const pso::Options got = run::swarm_options(e.stages[0], e.base_table);
  pso::Options expected = wanted;
  expected.seed = 21;  // the stage's
  CHECK(pso::to_json(got) == pso::to_json(expected));
  CHECK(got.initial_positions.empty());  // seed_base false

  // The stage's own keys are refused inside the block, and so are the names used before libpso's.
  for (const auto& [key, value, path] : {std::tuple{"seed", nlohmann::json(3), "/swarm/seed"},
                                         std::tuple{"initial_positions", nlohmann::json::array(), "/swarm/initial_positions"},
                                         std::tuple{"size", nlohmann::json(20), "/swarm/size"},
                                         std::tuple{"iterations", nlohmann::json(20), "/swarm/iterations"}}) {
    INFO(key);
    write_text(dir / "bad.json", head + nlohmann::json{{key, value}}.dump() + "}");
    CHECK_THROWS_WITH(run::load_experiment(dir / "bad.json"), Catch::Contains(std::string(path) + ":"));
  }
}

TEST_CASE("an experiment names generated sets beside field files, hashed by the generator's options, and named sets to judge on", "[run][experiment]") {
  const fs::path dir = fresh_dir("generated");
  auto experiment = [&](const std::string& fields, const std::string& extra = "") {
    write_text(dir / "g.json", R"({"name": "g", "bbcs": "all", "fields": [)" + fields +
                                   R"(], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "output": {"table": "t.json", "log": "l.csv"})" +
                                   extra + "}");
    return dir / "g.json";
  };
  std::string hand(1, '"');
  hand.append((kFields / "field02.json").string()).push_back('"');
  const std::string offices = R"({"generate": {"family": "office", "density": 0.3}, "seed": 3, "count": 4})";
  const run::Experiment e = run::load_experiment(experiment(offices + ", " + hand));
  REQUIRE(e.stages.size() == 1);
  const auto& fields = e.stages[0].fields;
  REQUIRE(fields.size() == 5);
  CHECK(fields[0].label() == "generated:office-s3-0000");
  CHECK(fields[3].name() == "office-s3-0003");
  CHECK(fields[4].name() == "field02");
  CHECK(e.stages[0].coding == cdb::RuleCoding::all());
  // The fields are the generator's, bit for bit.
  eval::GeneratorOptions options;
  options.density = 0.3;
  CHECK(eval::to_json(*fields[2].generated) == eval::to_json(eval::generate_field(options, 3, 2)));
  // The hash follows the set's options, seed and count; named sets do not enter it.
  const std::string with_sets = R"(, "sets": {"validation": {"fields": [{"generate": {"family": "rooms"}, "seed": 9, "count": 2}], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}}})";
  const run::Experiment judged = run::load_experiment(experiment(offices + ", " + hand, with_sets));
  CHECK(judged.hash == e.hash);
  REQUIRE(judged.sets.count("validation") == 1);
  CHECK(judged.sets.at("validation").fields.size() == 2);
  CHECK(run::load_experiment(experiment(R"({"generate": {"family": "office", "density": 0.3}, "seed": 4, "count": 4}, )" + hand)).hash != e.hash);
  CHECK(run::load_experiment(experiment(R"({"generate": {"family": "office", "density": 0.3}, "seed": 3, "count": 5}, )" + hand)).hash != e.hash);
  CHECK(run::load_experiment(experiment(R"({"generate": {"family": "office", "density": 0.4}, "seed": 3, "count": 4}, )" + hand)).hash != e.hash);
  // Faults name the entry.
  CHECK_THROWS_WITH(run::load_experiment(experiment(R"({"generate": {"family": "castle"}, "seed": 3, "count": 4})")),
                    Catch::Contains("/fields/0/generate"));
  CHECK_THROWS_WITH(run::load_experiment(experiment(R"({"generate": {"family": "office"}, "seed": 3})")),
                    Catch::Contains("/fields/0: missing required key \"count\""));
  CHECK_THROWS_WITH(run::load_experiment(experiment(offices + ", " + offices)), Catch::Contains("/fields/1: field office-s3-0000 is drawn twice"));
  // A joint stage runs on them and writes one summary for all eight bbcs.
  write_text(dir / "short.json", R"({"name": "s", "bbcs": "all", "fields": [)" + offices +
                                     R"(], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "swarm": {"swarm_size": 4, "max_iterations": 2},
                                     "protect": {"penalty": 0}, "output": {"table": ")" + (dir / "t.json").string() + R"(", "log": "l.csv"}})");
  run::StagedRun staged(run::load_experiment(dir / "short.json"));
  REQUIRE(staged.run());
  const nlohmann::json summary = run::to_json(staged.stages_done().at(0));
  CHECK(summary["bbcs"] == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
  CHECK(summary["codes"].size() == 8);
  CHECK(summary["fields"][0]["file"] == "generated:office-s3-0000");
  CHECK(staged.log().find("\n0,all,1,") != std::string::npos);
  const run::StageSummary back = run::stage_summary_from_json(summary, "x.json", "");
  CHECK(run::to_json(back) == summary);
}

TEST_CASE("a checkpoint taken in a stage of several bbcs reads back and resumes to the same bytes", "[run]") {
  // Regression: the checkpoint reader built the stage's problem from Stage::bbc, which is -1 for
  // "bbcs": [...], and refused every such checkpoint ("RuleCoding: bbc -1 is outside 0..7").
  const fs::path dir = fresh_dir("resume-multi");
  write_text(dir / "m.json", R"({"name": "m", "bbcs": [3, 7], "fields": [")" + (kFields / "field06.json").string() +
                                 R"("], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "swarm": {"swarm_size": 4, "max_iterations": 4},
      "output": {"table": "t.json", "log": "l.csv"}})");
  const run::Experiment e = run::load_experiment(dir / "m.json");
  run::StagedRun whole(e);
  while (!whole.done()) whole.step();
  run::StagedRun first(e);
  first.step();
  const std::string text = run::to_json(first.checkpoint(), e).dump();
  run::StagedRun resumed(e, run::checkpoint_from_json(nlohmann::json::parse(text), "cp.json", e));
  while (!resumed.done()) resumed.step();
  CHECK(resumed.log() == whole.log());
  CHECK(table_text(resumed.result()) == table_text(whole.result()));
}
