#include "psfc/run/checkpoint.hpp"

#include <Eigen/Core>

#include "psfc/io/atomic_file.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/pso/pso.hpp"
#include "psfc/run/stage_objective.hpp"

namespace psfc::run {

namespace {

// The swarm state must fit the stage it continues; checked here, with the rest of the file,
// so a bad one is refused before anything runs or is written (it used to surface only when
// the stage started). The problem's fitness is never called: from_state only reads.
void check_swarm_state(const nlohmann::json& state, const std::string& file, const Experiment& e,
                       const Checkpoint& c) {
  const Stage& stage = e.stages[c.stage];
  const pso::Problem problem =
      stage_problem(stage, [](const Eigen::Ref<const Eigen::MatrixXd>&, Eigen::Ref<Eigen::VectorXd> f) { f.setZero(); });
  (void)pso::Swarm::from_state(problem, swarm_options(stage, c.table), state, file, "/swarm");
}

}  // namespace

Checkpoint checkpoint_from_json(const nlohmann::json& doc, const std::string& file, const Experiment& e) {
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
  const nlohmann::json& done = r.value("stages_done");
  if (!done.is_array() || done.size() != c.stage) {
    r.fail("stages_done", "expected an array with one entry per finished stage");
  }
  for (std::size_t i = 0; i < done.size(); ++i) {
    c.stages_done.push_back(stage_summary_from_json(done[i], file, io::json_pointer_append(r.pointer("stages_done"), i)));
  }
  c.log = r.string("log");
  c.elapsed_s = r.number("elapsed_s", io::kNonNegative);
  r.finish();
  if (!c.swarm.is_null()) check_swarm_state(c.swarm, file, e, c);
  return c;
}

Checkpoint read_checkpoint(const std::filesystem::path& path, const Experiment& e) {
  return checkpoint_from_json(io::read_json_file(path), path.string(), e);
}

nlohmann::json to_json(const Checkpoint& c, const Experiment& e) {
  nlohmann::json done = nlohmann::json::array();
  for (const StageSummary& s : c.stages_done) done.push_back(to_json(s));
  return {{"format", kCheckpointFormat},
          {"version", kCheckpointVersion},
          {"experiment", e.file.string()},
          {"experiment_hash", e.hash},
          {"stage", c.stage},
          {"swarm", c.swarm},
          {"table", cdb::to_json(c.table)},
          {"stages_done", done},
          {"log", c.log},
          {"elapsed_s", c.elapsed_s}};
}

void save_checkpoint(const Checkpoint& c, const Experiment& e, const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  io::write_file_atomically(path, to_json(c, e).dump() + "\n");
}

}  // namespace psfc::run
