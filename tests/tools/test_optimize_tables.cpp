// Every rule table committed under results/ by psfc-optimize loads into the controller and
// scores, re-evaluated now, exactly the fitness recorded in its provenance.
#include <catch2/catch.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/controller.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/field.hpp"

namespace fs = std::filesystem;

namespace {

psfc::eval::Weights weights_of(const nlohmann::json& j) {
  return {j.at("c1").get<double>(), j.at("c2").get<double>(), j.at("c3").get<double>(), j.at("c4").get<double>()};
}

// Sum over the listed fields (paths relative to the table's folder), in order.
double rescore(const psfc::cdb::RuleTable& table, const fs::path& dir, const nlohmann::json& fields,
               const psfc::eval::Weights& w, std::vector<double>& per_field) {
  std::vector<std::shared_ptr<const psfc::eval::World>> worlds;
  for (const auto& f : fields) {
    worlds.push_back(std::make_shared<const psfc::eval::World>(psfc::eval::load_world(dir / f.at("file").get<std::string>())));
  }
  const auto scores = psfc::eval::evaluate_table(worlds, psfc::cdb::Controller(table), w);
  double total = 0.0;
  per_field.clear();
  for (const auto& s : scores) {
    total += s.terms.total;
    per_field.push_back(s.terms.total);
  }
  return total;
}

}  // namespace

TEST_CASE("every committed rule table re-evaluates to the fitness recorded in it") {
  const fs::path results = fs::path(PSFC_SOURCE_DIR) / "results";
  int tables = 0;
  for (const auto& entry : fs::directory_iterator(results)) {
    if (entry.path().extension() != ".json") continue;
    const nlohmann::json doc = psfc::io::read_json_file(entry.path());
    if (!doc.is_object() || doc.value("format", "") != "psfc-rule-table") continue;
    const auto& p = doc.at("provenance");
    if (p.value("tool", "") != "psfc-optimize") continue;
    ++tables;
    INFO(entry.path().string());
    const psfc::cdb::RuleTable table = psfc::cdb::load_rule_table(entry.path());
    const fs::path dir = entry.path().parent_path();
    std::vector<double> per_field;
    // The table as a whole: on the evaluation fields of a staged run, else on its one stage's.
    const nlohmann::json& fields = p.contains("evaluation") ? p["evaluation"]["fields"] : p["stages"][0]["fields"];
    const psfc::eval::Weights w = weights_of(p.at("weights"));
    CHECK(rescore(table, dir, fields, w, per_field) == p.at("fitness").get<double>());
    REQUIRE(per_field.size() == fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) CHECK(per_field[i] == fields[i].at("fitness").get<double>());
    // The last stage was scored on the final table too.
    const auto& last = p["stages"].back();
    CHECK(rescore(table, dir, last["fields"], weights_of(last["weights"]), per_field) == last["fitness"].get<double>());
  }
  CHECK(tables >= 1);
}
