// The stage objective's protection against another table ("protect": {"against": ...}): the
// penalty is counted from that table's fitness on the protected fields, computed here with the
// evaluator directly, not from the stage's base.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Core>

#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/run/experiment.hpp"
#include "run_support.hpp"
#include "psfc/run/field_source.hpp"
#include "psfc/run/stage_objective.hpp"

namespace fs = std::filesystem;
using namespace psfc;

namespace {

using test::fresh_dir;
using test::kFields;
using test::write_text;

std::string quoted_field(const char* name) { return test::quoted(kFields / name); }

}  // namespace

TEST_CASE("protection against another table counts the loss from that table's fitness", "[run][objective]") {
  const fs::path dir = fresh_dir("against");
  // The base: SFCR with bbc7's codes all "don't care" except goal seeking, a table that does
  // worse than SFCR on some of the protected fields.
  cdb::RuleTable base = cdb::named_table("sfcr");
  const cdb::RuleCoding all = cdb::RuleCoding::all();
  std::vector<int> codes = all.encode(base);
  for (std::size_t i = 0; i < codes.size(); i += 3) codes[i] = 0;
  base = all.decode(base, codes);
  cdb::save_rule_table(base, dir / "base.json");
  const std::string fields = quoted_field("field02.json") + ", " + quoted_field("field07.json") + ", " + quoted_field("field14.json");
  auto experiment = [&](const std::string& protect) {
    write_text(dir / "e.json", R"({"name": "e", "bbcs": "all", "base": "base.json", "fields": [)" + quoted_field("field04.json") +
                                   R"(], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "protect": )" + protect +
                                   R"(, "output": {"table": "t.json", "log": "l.csv"}})");
    return run::load_experiment(dir / "e.json");
  };
  const run::Experiment against = experiment(R"({"penalty": 100, "fields": [)" + fields + R"(], "against": "sfcr"})");
  const run::Experiment plain = experiment(R"({"penalty": 100, "fields": [)" + fields + R"(]})");
  CHECK(against.hash != plain.hash);
  const run::Stage& stage = against.stages.at(0);
  REQUIRE(stage.protect.against);

  run::WorldCache worlds;
  const auto training = worlds.get(stage.fields);
  const auto protected_worlds = worlds.get(*stage.protect.fields);
  const eval::Weights w{1, 1, 1, 1};
  const run::StageObjective with_against(stage, against.base_table, training, protected_worlds, w, 1, false);
  const run::StageObjective without(plain.stages.at(0), plain.base_table, training, protected_worlds, w, 1, false);

  // Independently: the base's and SFCR's fitness per field, from the evaluator.
  const auto base_scores = eval::evaluate_table(protected_worlds, cdb::Controller(base), w);
  const auto sfcr_scores = eval::evaluate_table(protected_worlds, cdb::Controller(cdb::named_table("sfcr")), w);
  double lost = 0.0;
  for (std::size_t i = 0; i < base_scores.size(); ++i) lost += std::max(0.0, base_scores[i].terms.total - sfcr_scores[i].terms.total);
  REQUIRE(lost > 0.0);  // the base is worse than SFCR somewhere, or the test proves nothing
  const double training_total = eval::evaluate_table(training, cdb::Controller(base), w).at(0).terms.total;
  CHECK(without.base_objective() == Approx(training_total).epsilon(1e-12));
  CHECK(with_against.base_objective() == Approx(training_total + 100.0 * lost).epsilon(1e-12));
  CHECK(with_against.rolled_protected() == protected_worlds.size());

  // SFCR's own codes lose nothing against SFCR.
  const std::vector<int> sfcr_codes = all.encode(cdb::named_table("sfcr"));
  Eigen::MatrixXd row(1, static_cast<Eigen::Index>(sfcr_codes.size()));
  for (std::size_t i = 0; i < sfcr_codes.size(); ++i) row(0, static_cast<Eigen::Index>(i)) = sfcr_codes[i];
  Eigen::VectorXd value(1);
  with_against(row, value);
  const double sfcr_training = eval::evaluate_table(training, cdb::Controller(cdb::named_table("sfcr")), w).at(0).terms.total;
  CHECK(value(0) == Approx(sfcr_training).epsilon(1e-12));

  // "against" needs "fields"; a missing table is named.
  CHECK_THROWS_WITH(experiment(R"({"penalty": 100, "against": "sfcr"})"), Catch::Contains("/protect/against") && Catch::Contains("give \"fields\" too"));
  CHECK_THROWS_WITH(experiment(R"({"penalty": 100, "fields": [)" + fields + R"(], "against": "nosuch.json"})"),
                    Catch::Contains("/protect/against") && Catch::Contains("no such file"));
}
