// An experiment's optimisation as a steppable value: each stage optimises one bbc's codes with
// libpso on the table built so far; step() runs one swarm iteration. What psfc-optimize, an MPI
// driver and the Python module all drive; they add only their command line, signals, progress
// display and file writing.
//
//   run::Experiment e = run::load_experiment("experiments/bbc7.json");
//   run::StagedRun staged(e);
//   while (!staged.done()) {
//     const run::StepReport& r = staged.step();   // r.record: best, mean, ... of the iteration
//     if (user_wants_to_stop) { run::save_checkpoint(staged.checkpoint(), e, "cp.json"); break; }
//   }
//   cdb::RuleTable table = staged.result();       // the codes of every stage, with provenance
//
// The same experiment and seed give the same table and log bytes, for any thread count and
// across a checkpoint and resume, whatever the iteration at which the run was interrupted.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "psfc/cdb/rule_table.hpp"
#include "psfc/pso/swarm.hpp"
#include "psfc/run/checkpoint.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/stage_objective.hpp"
#include "psfc/run/stage_summary.hpp"

namespace psfc::run {

/// What one step did.
struct StepReport {
  std::size_t stage = 0;             ///< 0-based index of the stage the iteration belongs to
  std::size_t stage_count = 0;       ///< stages in the experiment
  std::string bbcs;                  ///< the bbcs being optimised: "7", "all", "3+7" (cdb::RuleCoding::label)
  pso::IterationRecord record;       ///< the swarm's record of the iteration
  std::size_t stage_iterations = 0;  ///< the stage's iteration limit
  std::size_t stage_evaluations = 0; ///< distinct evaluations of this stage in this process
  std::size_t iterations_done = 0;   ///< iterations of the whole experiment done, counting those before a resume
  std::size_t iterations_total = 0;  ///< the experiment's iteration limits, summed
  bool stage_finished = false;       ///< this iteration ended its stage (see stages_done().back())
};

/// Settings that do not change the result.
struct RunOptions {
  std::string tool = "psfc-optimize";  ///< the provenance's "tool"
  /// Where each stage's swarm batches are rolled out (StageObjective::set_distributor); null:
  /// this process's OpenMP threads. psfc::mpi gives one per rank, every rank stepping its own
  /// StagedRun of the same experiment in lockstep.
  std::shared_ptr<eval::PairDistributor> distributor;
};

class StagedRun {
 public:
  /// A fresh run. The fields are loaded once, here (each file once, shared by every stage).
  explicit StagedRun(Experiment experiment, RunOptions options = {});
  /// Continues a checkpoint of the same experiment (read_checkpoint has checked it).
  StagedRun(Experiment experiment, Checkpoint from, RunOptions options = {});

  [[nodiscard]] bool done() const noexcept { return done_; }
  /// One iteration of the current stage's swarm. The first of a stage builds its objective and
  /// swarm on the table so far; the last puts the stage's best codes into the table and records
  /// its summary; after the last stage the provenance is computed. Throws std::logic_error
  /// when done().
  const StepReport& step();
  /// Steps until done(), a stop request or `observer` returning false; returns done().
  bool run(const std::function<bool(const StepReport&)>& observer = {});

  /// Asks run() to stop after the iteration in progress. Safe from a signal handler or another
  /// thread (it sets one lock-free atomic flag).
  void request_stop() noexcept { stop_requested_.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool stop_requested() const noexcept { return stop_requested_.load(std::memory_order_relaxed); }

  /// The state now, to resume from (between steps, before done()); throws std::logic_error
  /// after the run has ended.
  [[nodiscard]] Checkpoint checkpoint() const;

  [[nodiscard]] const Experiment& experiment() const noexcept { return experiment_; }
  /// The table built so far (the base table's codes for the stages not yet run).
  [[nodiscard]] const cdb::RuleTable& table() const noexcept { return table_; }
  [[nodiscard]] const std::vector<StageSummary>& stages_done() const noexcept { return stages_done_; }
  /// The per-iteration CSV: stage,bbc,iteration,evaluations,cache_hits,best,mean,diversity,inertia
  /// (no wall time, so a resumed run writes the same bytes).
  [[nodiscard]] const std::string& log() const noexcept { return log_; }
  /// Distinct evaluations and cache hits over every stage so far.
  [[nodiscard]] std::size_t evaluations() const noexcept;
  [[nodiscard]] std::size_t cache_hits() const noexcept;
  /// Run time, including the time before a resume [s].
  [[nodiscard]] double elapsed_s() const;

  /// The finished table: every stage's codes, the experiment's name and the provenance (tool,
  /// version, git commit, experiment file relative to the table's folder and hash, seed,
  /// evaluations, cache hits, the stage summaries, fitness, terms and weights: the evaluation
  /// fields' when the experiment has them). No wall time: the same seed gives the same bytes.
  /// Throws std::logic_error unless done().
  [[nodiscard]] const cdb::RuleTable& result() const;

 private:
  void start_stage();
  void finish_stage();
  void finish_run();
  [[nodiscard]] std::filesystem::path table_dir() const;

  Experiment experiment_;
  RunOptions options_;
  WorldCache worlds_;
  std::vector<std::vector<WorldPtr>> stage_worlds_;
  std::vector<WorldPtr> protected_worlds_;

  cdb::RuleTable table_;
  std::vector<StageSummary> stages_done_;
  std::string log_;
  std::size_t stage_ = 0;                    // the current (or next) stage
  std::optional<nlohmann::json> resume_state_;  // swarm state of stage_ when resuming mid-stage
  std::unique_ptr<StageObjective> objective_;   // of the current stage, while it runs
  std::optional<pso::Swarm> swarm_;
  std::size_t stage_evaluations_at_start_ = 0;
  std::size_t iterations_before_ = 0;       // iteration limits of the stages before stage_
  std::size_t iterations_total_ = 0;
  StepReport report_;
  bool done_ = false;
  cdb::RuleTable result_;
  std::atomic<bool> stop_requested_{false};
  double elapsed_before_s_ = 0.0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace psfc::run
