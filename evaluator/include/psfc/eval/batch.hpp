// The batch evaluator (SPEC §5, §6): libpso's batch fitness for rule codes, one bbc's or several
// bbcs' at once (cdb::RuleCoding). Every (particle, field) rollout runs in one OpenMP loop;
// results are summed per particle in field order, so the fitness is bit-identical for any
// thread count. A row may also carry behaviour parameters after its codes
// (BatchOptions::behaviour_coding): each row then drives its own, repaired, behaviours.
//
//   psfc::eval::BatchEvaluator eval(worlds, psfc::cdb::sfcr(), 7, weights);
//   problem.fitness = std::ref(eval);   // matches psfc::pso::BatchFitness
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <optional>

#include "psfc/cdb/behaviour_coding.hpp"
#include "psfc/cdb/behaviours.hpp"
#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/rule_coding.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/rollout.hpp"

namespace psfc::eval {

class BatchEvaluator;

/// Spreads a batch's (row, field) rollouts beyond this process (psfc::mpi implements it over MPI
/// ranks). Why an interface here: the batch is the only place where the work is embarrassingly
/// parallel, and the swarm, the stage objective and the staged run above it must not know where
/// rollouts run. A distributor must fill every pair with exactly the value the local loop would
/// give (it calls evaluate_pairs on some process for each pair), so the fitness bits do not
/// depend on it. Null (the default) is the local OpenMP loop.
class PairDistributor {
 public:
  virtual ~PairDistributor() = default;
  /// values[p * fields + f] = fitness of row p on field f; missed (empty when not wanted) the
  /// same layout for the targets not reached. Throws to abandon the batch.
  virtual void evaluate(const BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
                        std::span<double> values, std::span<int> missed) = 0;
};

struct BatchOptions {
  int threads = 0;           ///< OpenMP threads; 0 = all available
  RolloutOptions rollout;    ///< robot, reach radius, noise (noise keys: field index, rollout = row)
  /// The four behaviours' parameters; unset: the base table's own (RuleTable::behaviours),
  /// else the defaults.
  std::optional<cdb::BehaviourParams> behaviours;
  /// Behaviour parameters each row sets after its rule codes (none by default): a row is then
  /// coding().dimension() codes followed by behaviour_coding.dimension() numbers, decoded onto
  /// the behaviours above with cdb::BehaviourCoding::decode (repaired, always valid).
  cdb::BehaviourCoding behaviour_coding;
};

class BatchEvaluator {
 public:
  /// Throws std::invalid_argument for no worlds (or a bbc outside 0..7).
  BatchEvaluator(std::vector<std::shared_ptr<const World>> worlds, cdb::RuleTable base, cdb::RuleCoding coding,
                 Weights weights, BatchOptions options = {});
  BatchEvaluator(std::vector<std::shared_ptr<const World>> worlds, cdb::RuleTable base, int bbc, Weights weights,
                 BatchOptions options = {})
      : BatchEvaluator(std::move(worlds), std::move(base), cdb::RuleCoding::single(bbc), weights, options) {}

  /// libpso's batch signature: each row holds the decoded codes (-1/0/1) of one particle
  /// (coding().dimension() of them), then its behaviour parameters if any
  /// (BatchOptions::behaviour_coding); fills the summed fitness per row.
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                  Eigen::Ref<Eigen::VectorXd> fitness) const;
  /// The same, per field: per_field(row, field) = fitness of that particle on that field.
  void evaluate_fields(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                       Eigen::Ref<Eigen::MatrixXd> per_field) const;
  /// The same, and unreached(row, field) = that particle's targets not reached on that field.
  void evaluate_fields(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::MatrixXd> per_field,
                       Eigen::Ref<Eigen::MatrixXd> unreached) const;

  /// Only the given pairs k = row * field_count() + field (any order, each < rows * fields):
  /// values[i] (and missed[i] when missed is not empty) for pairs[i], the same bits evaluate_fields
  /// gives for that pair. What a PairDistributor runs on each process for its share.
  void evaluate_pairs(const Eigen::Ref<const Eigen::MatrixXd>& positions, std::span<const std::uint32_t> pairs,
                      std::span<double> values, std::span<int> missed) const;
  /// Routes every later batch through `distributor` (null: back to the local loop).
  void set_distributor(std::shared_ptr<PairDistributor> distributor) noexcept { distributor_ = std::move(distributor); }

  /// The base table with the coding's rules taken from one particle's codes, and its behaviours
  /// (RuleTable::behaviours) from the particle's behaviour parameters when the options tune
  /// them, or from BatchOptions::behaviours when given.
  [[nodiscard]] cdb::RuleTable table_for(const Eigen::Ref<const Eigen::VectorXd>& codes) const;
  /// Numbers per row: codes, then behaviour parameters.
  [[nodiscard]] std::size_t dimension() const noexcept {
    return coding_.dimension() + options_.behaviour_coding.dimension();
  }

  const cdb::RuleCoding& coding() const noexcept { return coding_; }
  std::size_t field_count() const noexcept { return worlds_.size(); }
  const Weights& weights() const noexcept { return weights_; }

 private:
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::MatrixXd> per_field,
                Eigen::MatrixXd* unreached) const;
  std::vector<cdb::Controller> controllers(const Eigen::Ref<const Eigen::MatrixXd>& positions) const;
  void rollout_pair(const std::vector<cdb::Controller>& controllers, std::size_t p, std::size_t f, double& value,
                    int* missed) const;

  std::vector<std::shared_ptr<const World>> worlds_;
  cdb::RuleTable base_;
  cdb::RuleCoding coding_;
  Weights weights_;
  BatchOptions options_;
  std::shared_ptr<PairDistributor> distributor_;
};

/// One whole rule table on each world (in parallel over worlds, deterministic): the per-field
/// outcome and terms, for psfc-eval and Table II.
struct FieldScore {
  std::string field;        ///< the field's name
  RolloutOutcome outcome;   ///< what happened
  FitnessTerms terms;       ///< eq. 5 with the given weights
  bool reached_all = false; ///< every target reached
};
[[nodiscard]] std::vector<FieldScore> evaluate_table(
    const std::vector<std::shared_ptr<const World>>& worlds, const cdb::Controller& controller,
    const Weights& weights, const BatchOptions& options = {});
/// The same on the listed fields only (indices into `worlds`, noise keyed by that index, as
/// above); the other entries stay default. What psfc::mpi gives each rank of psfc-eval.
[[nodiscard]] std::vector<FieldScore> evaluate_table(
    const std::vector<std::shared_ptr<const World>>& worlds, const cdb::Controller& controller,
    const Weights& weights, const BatchOptions& options, std::span<const std::size_t> fields);
/// One field's score from its outcome (what evaluate_table reports for it).
[[nodiscard]] FieldScore field_score(const World& world, const RolloutOutcome& outcome, const Weights& weights);

}  // namespace psfc::eval
