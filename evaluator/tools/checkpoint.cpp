#include "checkpoint.hpp"

#include <cstdint>

#include "psfc/cdb/json_input.hpp"

namespace psfc::tools {

Checkpoint checkpoint_from_json(const nlohmann::json& doc, const std::string& file, const eval::Experiment& e) {
  cdb::JsonObjectReader r(doc, file);
  if (r.string("format") != kCheckpointFormat) r.fail("format", std::string("expected \"") + kCheckpointFormat + "\"");
  r.integer("version", kCheckpointVersion, kCheckpointVersion);
  (void)r.string("experiment");
  const std::string hash = r.string("experiment_hash");
  if (hash != e.hash) {
    r.fail("experiment_hash", "this checkpoint belongs to another experiment (or other seed or fields): " +
                                  hash + ", but " + e.file.string() + " with these options is " + e.hash);
  }
  Checkpoint c;
  c.stage = static_cast<std::size_t>(r.integer("stage", 0, static_cast<int>(e.stages.size()) - 1));
  c.swarm = r.value("swarm");
  if (!c.swarm.is_null() && !c.swarm.is_object()) r.fail("swarm", "expected a swarm state object or null");
  c.table = cdb::rule_table_from_json(r.value("table"), file);
  c.stages_done = r.value("stages_done");
  if (!c.stages_done.is_array() || c.stages_done.size() != c.stage) {
    r.fail("stages_done", "expected an array with one entry per finished stage");
  }
  // psfc-optimize adds up these counters of every finished stage on resume (issue 7: a summary
  // without them escaped as a json out_of_range, found by fuzz-checkpoint).
  for (std::size_t i = 0; i < c.stages_done.size(); ++i) {
    const std::string at = cdb::json_pointer_append(r.pointer("stages_done"), i);
    const nlohmann::json& summary = c.stages_done[i];
    if (!summary.is_object()) {
      throw cdb::InputError(file, at, "expected a stage summary object, got " + cdb::json_type_name(summary));
    }
    for (const char* key : {"evaluations", "cache_hits"}) {
      const auto count = summary.find(key);
      const bool whole_count = count != summary.end() && count->is_number_integer() &&
                               (count->is_number_unsigned() || count->get<std::int64_t>() >= 0);
      if (!whole_count) {
        throw cdb::InputError(file, cdb::json_pointer_append(at, key),
                              "expected the stage's count, a whole number >= 0");
      }
    }
  }
  c.log = r.string("log");
  c.elapsed_s = r.number("elapsed_s", cdb::kNonNegative);
  r.finish();
  return c;
}

Checkpoint read_checkpoint(const std::filesystem::path& path, const eval::Experiment& e) {
  return checkpoint_from_json(cdb::read_json_file(path), path.string(), e);
}

}  // namespace psfc::tools
