// The checkpoint psfc-optimize writes on SIGINT/SIGTERM and reads back with --resume.
//
// A checkpoint names the experiment by its content hash (experiment.hpp), so resuming with a
// changed experiment, seed or field set is refused. It holds the stage to continue, that stage's
// swarm state (libpso's Swarm::state_json, or null when the stage starts fresh), the table built
// so far, one summary per finished stage, the log so far and the elapsed time.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/experiment.hpp"

namespace psfc::tools {

inline constexpr const char* kCheckpointFormat = "psfc-checkpoint";
inline constexpr int kCheckpointVersion = 1;

struct Checkpoint {
  std::size_t stage = 0;                               ///< index of the stage to continue
  nlohmann::json swarm;                                ///< swarm state; null: the stage starts fresh
  cdb::RuleTable table;                                ///< the table built so far
  nlohmann::json stages_done = nlohmann::json::array();  ///< one summary per finished stage
  std::string log;                                     ///< the CSV log so far
  double elapsed_s = 0.0;                              ///< run time before the interruption, s
};

/// Checks `doc` (read from `file`) against experiment `e`; throws io::InputError naming the file
/// and JSON path of the first fault. Each finished stage's summary must be an object with
/// whole-number "evaluations" and "cache_hits" (the resumed run adds them up); its other members
/// are copied into the table's provenance unchecked. The swarm state is checked here too
/// (Swarm::from_state against the stage it continues), so a bad checkpoint is refused before
/// anything runs.
[[nodiscard]] Checkpoint checkpoint_from_json(const nlohmann::json& doc, const std::string& file,
                                              const eval::Experiment& e);

/// Reads and checks a checkpoint file (see checkpoint_from_json).
[[nodiscard]] Checkpoint read_checkpoint(const std::filesystem::path& path, const eval::Experiment& e);

}  // namespace psfc::tools
