// Stages that tune the behaviours (issue 16): "behaviours" alone ("bbcs": "none", a continuous
// problem) or jointly with codes (a mixed one). The result table carries the tuned behaviours,
// scores what the run recorded when re-evaluated independently, and a run resumed from any
// iteration ends with the same bytes.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/run/checkpoint.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/field_source.hpp"
#include "psfc/run/staged_run.hpp"
#include "run_support.hpp"

namespace fs = std::filesystem;
using namespace psfc;

namespace {

using test::fresh_dir;
using test::kFields;
using test::quoted;
using test::write_text;

run::Experiment behaviour_experiment(const fs::path& dir, const std::string& coding, const std::string& behaviours,
                                     const std::string& swarm) {
  write_text(dir / "e.json", R"({"name": "tune", )" + coding + R"(, "behaviours": )" + behaviours +
                                 R"(, "fields": [)" + quoted(kFields / "field06.json") + ", " + quoted(kFields / "field04.json") +
                                 R"(], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "swarm": )" + swarm +
                                 R"(, "seed": 4, "output": {"table": )" + quoted(dir / "t.json") + R"(, "log": "l.csv"}})");
  return run::load_experiment(dir / "e.json");
}

void finish(run::StagedRun& r) {
  while (!r.done()) r.step();
}

}  // namespace

TEST_CASE("a behaviours-only stage tunes the selected parameters, never ends worse than its base, and its table re-evaluates to the recorded fitness", "[run][behaviours]") {
  const fs::path dir = fresh_dir("behaviours");
  const run::Experiment e = behaviour_experiment(dir, R"("bbcs": "none")", R"(["goal"])",
                                                 R"({"velocity": "comprehensive_learning", "topology": "von_neumann", "swarm_size": 8, "max_iterations": 5})");
  const run::Stage& stage = e.stages.at(0);
  CHECK(stage.coding.is_none());
  CHECK(stage.behaviours.dimension() == 12);
  run::StagedRun r(e);
  finish(r);
  const cdb::RuleTable& table = r.result();
  REQUIRE(table.behaviours);
  CHECK(table.bbcs == cdb::sfcr().bbcs);  // no code searched
  // Only goal parameters moved.
  CHECK(table.behaviours->wall == cdb::BehaviourParams{}.wall);
  CHECK(table.behaviours->obs == cdb::BehaviourParams{}.obs);
  CHECK_FALSE(table.behaviours->goal == cdb::BehaviourParams{}.goal);

  // Independently: the saved table's file, loaded and evaluated as psfc-eval does.
  cdb::save_rule_table(table, dir / "saved.json");
  const cdb::RuleTable loaded = cdb::load_rule_table(dir / "saved.json");
  REQUIRE(loaded.behaviours == table.behaviours);
  run::WorldCache worlds;
  double sum = 0.0, base_sum = 0.0;
  const eval::Weights w{1, 1, 1, 1};
  for (const auto& s : eval::evaluate_table(worlds.get(stage.fields), cdb::Controller(loaded), w)) sum += s.terms.total;
  for (const auto& s : eval::evaluate_table(worlds.get(stage.fields), cdb::Controller(cdb::sfcr()), w)) base_sum += s.terms.total;
  CHECK(r.stages_done().at(0).terms.total == Approx(sum).epsilon(1e-12));
  CHECK(sum <= base_sum);  // the base is particle 0
  CHECK(r.stages_done().at(0).behaviours.size() == 12);
  const nlohmann::json summary = run::to_json(r.stages_done().at(0));
  CHECK(summary["behaviours"]["goal.near_full_m"] == table.behaviours->goal.near_full_m);
  CHECK(summary["bbcs"].empty());
}

TEST_CASE("a joint stage of codes and behaviours is a mixed problem, local search and mutation work on its codes, resume gives the same bytes", "[run][behaviours]") {
  const fs::path dir = fresh_dir("joint");
  const run::Experiment e = behaviour_experiment(
      dir, R"("bbc": 7)", R"(["obs.v_*", "goal.near_full_m"])",
      R"({"velocity": "inertia", "inertia": "sigmoid", "topology": "ring", "swarm_size": 6, "max_iterations": 6, "local_search_stall": 1, "mutation_probability": 0.1})");
  const run::Stage& stage = e.stages.at(0);
  CHECK(stage.behaviours.dimension() == 4);
  run::StagedRun whole(e);
  finish(whole);
  const std::string table = cdb::rule_table_text(whole.result()), log = whole.log();
  CHECK_THAT(table, Catch::Contains("behaviour_parameters"));
  for (std::size_t after = 1; after < 6; ++after) {
    INFO("stopped after " << after);
    run::StagedRun first(e);
    for (std::size_t k = 0; k < after; ++k) first.step();
    const std::string text = run::to_json(first.checkpoint(), e).dump();
    run::StagedRun resumed(e, run::checkpoint_from_json(nlohmann::json::parse(text), "cp.json", e));
    finish(resumed);
    CHECK(resumed.log() == log);
    CHECK(cdb::rule_table_text(resumed.result()) == table);
  }
  // The experiment hash names the tuned parameters.
  const run::Experiment other = behaviour_experiment(
      dir, R"("bbc": 7)", R"(["obs.v_*"])",
      R"({"velocity": "inertia", "inertia": "sigmoid", "topology": "ring", "swarm_size": 6, "max_iterations": 6, "local_search_stall": 1, "mutation_probability": 0.1})");
  CHECK(other.hash != e.hash);
}

TEST_CASE("bad behaviour selections are refused with the file and JSON path", "[run][behaviours][experiment]") {
  const fs::path dir = fresh_dir("bad-behaviours");
  const std::string swarm = R"({"swarm_size": 4, "max_iterations": 2})";
  CHECK_THROWS_WITH(behaviour_experiment(dir, R"("bbcs": "none")", R"(["gaol"])", swarm),
                    Catch::Contains("e.json") && Catch::Contains("/behaviours") && Catch::Contains("\"gaol\" matches no parameter"));
  CHECK_THROWS_WITH(behaviour_experiment(dir, R"("bbcs": "none")", R"([])", swarm), Catch::Contains("/behaviours"));
  CHECK_THROWS_WITH(behaviour_experiment(dir, R"("bbcs": "none")", R"([3])", swarm), Catch::Contains("/behaviours/0"));
  write_text(dir / "n.json", R"({"name": "n", "bbcs": "none", "fields": [)" + quoted(kFields / "field06.json") +
                                 R"(], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "output": {"table": "t.json", "log": "l.csv"}})");
  CHECK_THROWS_WITH(run::load_experiment(dir / "n.json"), Catch::Contains("/bbcs") && Catch::Contains("give \"behaviours\""));
}
