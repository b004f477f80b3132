#include "psfc/run/stage_summary.hpp"

#include <string_view>

#include "psfc/io/json_reader.hpp"
#include "psfc/pso/names.hpp"

namespace psfc::run {
namespace {

nlohmann::json weights_json(const eval::Weights& w) { return {{"c1", w.c1}, {"c2", w.c2}, {"c3", w.c3}, {"c4", w.c4}}; }

// A count (evaluations, iterations, ...): a JSON integer >= 0.
std::size_t read_count(io::JsonObjectReader& r, std::string_view key) {
  const nlohmann::json& v = r.value(key);
  if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0)) {
    r.fail(key, "expected a non-negative integer, got " + v.dump());
  }
  return v.get<std::size_t>();
}

eval::Weights read_weights(io::JsonObjectReader r) {
  eval::Weights w;
  w.c1 = r.number("c1", io::kNonNegative);
  w.c2 = r.number("c2", io::kNonNegative);
  w.c3 = r.number("c3", io::kNonNegative);
  w.c4 = r.number("c4", io::kNonNegative);
  r.finish();
  return w;
}

pso::StopReason read_stop_reason(io::JsonObjectReader& r) {
  const std::string name = r.string("stop_reason");
  if (const auto reason = pso::from_string<pso::StopReason>(name)) return *reason;
  r.fail("stop_reason", "expected one of " + pso::quoted_names<pso::StopReason>() + ", got \"" + name + "\"");
}
// One bbc's codes: an array of 5 codes per active behaviour.
cdb::BbcRules read_codes(io::JsonObjectReader& codes, int bbc, const std::string& file) {
  cdb::BbcRules rules;
  for (int b = 0; b < cdb::kBehaviourCount; ++b) {
    const auto behaviour = static_cast<cdb::Behaviour>(b);
    if (!cdb::is_active(bbc, behaviour)) continue;
    const std::string key(cdb::behaviour_name(behaviour));
    const std::vector<double> code = codes.number_array(key, cdb::kInputCount, {.min = -1.0, .max = 1.0});
    for (int j = 0; j < cdb::kInputCount; ++j) {
      const double c = code[static_cast<std::size_t>(j)];
      if (c != static_cast<int>(c)) {
        throw io::InputError(file, io::json_pointer_append(codes.pointer(key), static_cast<std::size_t>(j)),
                             "expected a rule code -1, 0 or 1");
      }
      rules.codes[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)] = static_cast<std::int8_t>(c);
    }
  }
  return rules;
}

nlohmann::json codes_json(int bbc, const cdb::BbcRules& rules) {
  nlohmann::json codes = nlohmann::json::object();
  for (int b = 0; b < cdb::kBehaviourCount; ++b) {
    const auto behaviour = static_cast<cdb::Behaviour>(b);
    if (!cdb::is_active(bbc, behaviour)) continue;
    const cdb::RuleCode& code = rules.codes[static_cast<std::size_t>(b)];
    codes[std::string(cdb::behaviour_name(behaviour))] = std::vector<int>(code.begin(), code.end());
  }
  return codes;
}

}  // namespace

nlohmann::json to_json(const StageSummary& s) {
  nlohmann::json fields = nlohmann::json::array();
  for (const FieldFitness& f : s.fields) fields.push_back({{"field", f.field}, {"file", f.file}, {"fitness", f.fitness}});
  nlohmann::json j = {{"stage", s.stage},
                      {"name", s.name},
                      {"file", s.file},
                      {"seed", s.seed},
                      {"weights", weights_json(s.weights)},
                      {"fields", fields},
                      {"fitness", s.terms.total},
                      {"terms", {{"time", s.terms.time}, {"way", s.terms.way}, {"coll", s.terms.coll}, {"wall", s.terms.wall}}},
                      {"objective", s.objective},
                      {"base_objective", s.base_objective},
                      {"evaluations", s.evaluations},
                      {"cache_hits", s.cache_hits},
                      {"iterations", s.iterations},
                      {"stop_reason", pso::to_string(s.stop_reason)}};
  const std::vector<int>& bbcs = s.coding.bbcs();
  if (s.coding.is_single()) {
    j["bbc"] = bbcs.front();
    j["codes"] = codes_json(bbcs.front(), s.rules.at(0));
    j["rules"] = cdb::describe_bbc_rules(bbcs.front(), s.rules.at(0));
  } else {
    j["bbcs"] = bbcs;
    j["codes"] = nlohmann::json::object();
    j["rules"] = nlohmann::json::object();
    for (std::size_t k = 0; k < bbcs.size(); ++k) {
      const std::string key = "bbc" + std::to_string(bbcs[k]);
      j["codes"][key] = codes_json(bbcs[k], s.rules.at(k));
      j["rules"][key] = cdb::describe_bbc_rules(bbcs[k], s.rules.at(k));
    }
  }
  if (!s.behaviours.empty()) {
    j["behaviours"] = nlohmann::json::object();
    for (const auto& [name, value] : s.behaviours) j["behaviours"][name] = value;
  }
  return j;
}

StageSummary stage_summary_from_json(const nlohmann::json& json, const std::string& file, const std::string& pointer) {
  if (!json.is_object()) throw io::InputError(file, pointer, "expected a stage summary object, got " + io::json_type_name(json));
  io::JsonObjectReader r(json, file, pointer);
  StageSummary s;
  s.evaluations = read_count(r, "evaluations");
  s.cache_hits = read_count(r, "cache_hits");
  s.stage = read_count(r, "stage");
  s.name = r.string("name");
  s.file = r.string("file");
  if (r.has("bbcs")) {
    std::vector<int> bbcs;
    for (const double b : r.number_array("bbcs", 0, {.min = 0.0, .max = cdb::kBbcCount - 1})) bbcs.push_back(static_cast<int>(b));
    try {
      s.coding = bbcs.empty() ? cdb::RuleCoding::none() : cdb::RuleCoding(bbcs);
    } catch (const std::invalid_argument& e) {
      r.fail("bbcs", e.what());
    }
  } else {
    s.coding = cdb::RuleCoding::single(r.integer("bbc", 0, cdb::kBbcCount - 1));
  }
  s.seed = read_count(r, "seed");
  s.weights = read_weights(r.object("weights"));
  const nlohmann::json& fields = r.array("fields");
  for (std::size_t i = 0; i < fields.size(); ++i) {
    io::JsonObjectReader f(fields[i], file, io::json_pointer_append(r.pointer("fields"), i));
    s.fields.push_back({f.string("field"), f.string("file"), f.number("fitness")});
    f.finish();
  }
  s.terms.total = r.number("fitness");
  io::JsonObjectReader terms = r.object("terms");
  s.terms.time = terms.number("time");
  s.terms.way = terms.number("way");
  s.terms.coll = terms.number("coll");
  s.terms.wall = terms.number("wall");
  terms.finish();
  s.objective = r.number("objective");
  s.base_objective = r.number("base_objective");
  s.iterations = read_count(r, "iterations");
  s.stop_reason = read_stop_reason(r);
  io::JsonObjectReader codes = r.object("codes");
  for (const int bbc : s.coding.bbcs()) {
    if (s.coding.is_single()) {
      s.rules.push_back(read_codes(codes, bbc, file));
    } else {
      io::JsonObjectReader of_bbc = codes.object("bbc" + std::to_string(bbc));
      s.rules.push_back(read_codes(of_bbc, bbc, file));
      of_bbc.finish();
    }
  }
  codes.finish();
  (void)r.value("rules");  // the codes in words: derived, rewritten from the codes
  if (r.has("behaviours")) {
    io::JsonObjectReader tuned = r.object("behaviours");
    const nlohmann::json& values = r.value("behaviours");
    for (auto it = values.begin(); it != values.end(); ++it) s.behaviours.emplace_back(it.key(), tuned.number(it.key()));
    tuned.finish();
  }
  r.finish();
  return s;
}

}  // namespace psfc::run
