// Every rule table committed under results/ by psfc-optimize loads into the controller and
// scores, re-evaluated now, exactly the fitness recorded in its provenance (generated fields
// drawn again from the experiment it names: results/general.json's 200).
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/controller.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/field_source.hpp"

namespace fs = std::filesystem;

namespace {

psfc::eval::Weights weights_of(const nlohmann::json& j) {
  return {j.at("c1").get<double>(), j.at("c2").get<double>(), j.at("c3").get<double>(), j.at("c4").get<double>()};
}

// The fields a provenance lists: files relative to the table's folder, and generated fields
// ("generated:<name>") drawn again from the experiment the provenance names.
class ProvenanceFields {
 public:
  ProvenanceFields(const fs::path& dir, const nlohmann::json& provenance) : dir_(dir) {
    if (!provenance.contains("experiment")) return;
    const fs::path experiment = dir / provenance.at("experiment").get<std::string>();
    if (!fs::exists(experiment)) return;
    for (const psfc::run::Stage& stage : psfc::run::load_experiment(experiment).stages) {
      for (const psfc::run::FieldSource& f : stage.fields) {
        if (f.generated) generated_.emplace(f.label(), f);
      }
    }
  }
  std::shared_ptr<const psfc::eval::World> world(const std::string& label) {
    const auto g = generated_.find(label);
    if (g != generated_.end()) return cache_.get(g->second);
    return std::make_shared<const psfc::eval::World>(psfc::eval::load_world(dir_ / label));
  }

 private:
  fs::path dir_;
  std::map<std::string, psfc::run::FieldSource> generated_;
  psfc::run::WorldCache cache_;
};

// Sum over the listed fields, in order.
double rescore(const psfc::cdb::RuleTable& table, ProvenanceFields& source, const nlohmann::json& fields,
               const psfc::eval::Weights& w, std::vector<double>& per_field) {
  std::vector<std::shared_ptr<const psfc::eval::World>> worlds;
  for (const auto& f : fields) worlds.push_back(source.world(f.at("file").get<std::string>()));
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
    ProvenanceFields source(entry.path().parent_path(), p);
    std::vector<double> per_field;
    // The table as a whole: on the evaluation fields of a staged run, else on its one stage's.
    const nlohmann::json& fields = p.contains("evaluation") ? p["evaluation"]["fields"] : p["stages"][0]["fields"];
    const psfc::eval::Weights w = weights_of(p.at("weights"));
    CHECK(rescore(table, source, fields, w, per_field) == p.at("fitness").get<double>());
    REQUIRE(per_field.size() == fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) CHECK(per_field[i] == fields[i].at("fitness").get<double>());
    // The last stage was scored on the final table too.
    const auto& last = p["stages"].back();
    CHECK(rescore(table, source, last["fields"], weights_of(last["weights"]), per_field) == last["fitness"].get<double>());
  }
  CHECK(tables >= 1);
}
