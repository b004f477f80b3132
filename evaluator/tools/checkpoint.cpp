#include "checkpoint.hpp"

#include <Eigen/Core>

#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/pso/pso.hpp"

namespace psfc::tools {

namespace {

// The swarm state must fit the stage it continues; checked here, with the rest of the file,
// so a bad one is refused before anything runs or is written (it used to surface only when
// the stage started). The problem's fitness is never called: from_state only reads.
void check_swarm_state(const nlohmann::json& state, const std::string& file, const eval::Experiment& e,
                       const Checkpoint& c) {
  const eval::Stage& stage = e.stages[c.stage];
  const pso::Problem problem = pso::Problem::integer(
      static_cast<std::size_t>(cdb::particle_length(stage.bbc)), -1, 1,
      [](const Eigen::Ref<const Eigen::MatrixXd>&, Eigen::Ref<Eigen::VectorXd> f) { f.setZero(); });
  (void)pso::Swarm::from_state(problem, eval::swarm_options(stage, c.table), state, file, "/swarm");
}

// One finished stage's summary: the counts the resumed run adds up must be there.
void check_stage_done(const nlohmann::json& done, const std::string& file, const std::string& pointer) {
  if (!done.is_object()) throw io::InputError(file, pointer, "expected a stage summary object, got " + io::json_type_name(done));
  for (const char* key : {"evaluations", "cache_hits"}) {
    const auto it = done.find(key);
    if (it == done.end()) throw io::InputError(file, pointer, std::string("missing required key \"") + key + "\"");
    if (!it->is_number_integer() || (!it->is_number_unsigned() && it->get<std::int64_t>() < 0)) {
      throw io::InputError(file, io::json_pointer_append(pointer, std::string_view(key)),
                            "expected a non-negative integer, got " + it->dump());
    }
  }
}

}  // namespace

Checkpoint checkpoint_from_json(const nlohmann::json& doc, const std::string& file, const eval::Experiment& e) {
  io::JsonObjectReader r(doc, file);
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
  try {
    c.table = cdb::rule_table_from_json(r.value("table"), file);
  } catch (const io::InputError& error) {  // the table's paths are relative to "/table"
    throw io::InputError(file, r.pointer("table") + error.json_path(), error.message());
  }
  c.stages_done = r.value("stages_done");
  if (!c.stages_done.is_array() || c.stages_done.size() != c.stage) {
    r.fail("stages_done", "expected an array with one entry per finished stage");
  }
  for (std::size_t i = 0; i < c.stages_done.size(); ++i) {
    check_stage_done(c.stages_done[i], file, io::json_pointer_append(r.pointer("stages_done"), i));
  }
  c.log = r.string("log");
  c.elapsed_s = r.number("elapsed_s", io::kNonNegative);
  r.finish();
  if (!c.swarm.is_null()) check_swarm_state(c.swarm, file, e, c);
  return c;
}

Checkpoint read_checkpoint(const std::filesystem::path& path, const eval::Experiment& e) {
  return checkpoint_from_json(io::read_json_file(path), path.string(), e);
}

}  // namespace psfc::tools
