// A staged run's state between two iterations, to continue it later bit for bit: psfc-optimize
// writes one on SIGINT/SIGTERM (or --stop-after) and reads it back with --resume.
//
//   run::StagedRun run(experiment);
//   ... run.step() ...
//   run::save_checkpoint(run.checkpoint(), experiment, "table.json.checkpoint.json");
//   run::StagedRun resumed(experiment, run::read_checkpoint("table.json.checkpoint.json", experiment));
//
// A checkpoint names the experiment by its content hash (experiment.hpp), so resuming with a
// changed experiment, seed or field set is refused. It holds the stage to continue, that stage's
// swarm state (libpso's Swarm::state_json, or null when the stage starts fresh), the table built
// so far, one summary per finished stage, the log so far and the elapsed time.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/rule_table.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/stage_summary.hpp"

namespace psfc::run {

inline constexpr const char* kCheckpointFormat = "psfc-checkpoint";
inline constexpr int kCheckpointVersion = 1;

struct Checkpoint {
  std::size_t stage = 0;                  ///< index of the stage to continue
  nlohmann::json swarm;                   ///< swarm state; null: the stage starts fresh
  cdb::RuleTable table;                   ///< the table built so far
  std::vector<StageSummary> stages_done;  ///< one per finished stage
  std::string log;                        ///< the CSV log so far
  double elapsed_s = 0.0;                 ///< run time before the interruption [s]
};

/// The file form: {"format", "version", "experiment" (its file), "experiment_hash", "stage",
/// "swarm", "table", "stages_done", "log", "elapsed_s"}.
[[nodiscard]] nlohmann::json to_json(const Checkpoint& checkpoint, const Experiment& e);

/// Checks `doc` (read from `file`) against experiment `e`; throws io::InputError naming the file
/// and JSON path of the first fault. The swarm state is checked here too (Swarm::from_state
/// against the stage it continues), so a bad checkpoint is refused before anything runs.
[[nodiscard]] Checkpoint checkpoint_from_json(const nlohmann::json& doc, const std::string& file, const Experiment& e);

/// Reads and checks a checkpoint file (see checkpoint_from_json).
[[nodiscard]] Checkpoint read_checkpoint(const std::filesystem::path& path, const Experiment& e);

/// Writes it atomically (io::write_file_atomically), creating the folder if needed.
void save_checkpoint(const Checkpoint& checkpoint, const Experiment& e, const std::filesystem::path& path);

}  // namespace psfc::run
