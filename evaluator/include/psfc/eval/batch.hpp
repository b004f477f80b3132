// The batch evaluator (SPEC §5, §6): libpso's batch fitness for rule codes, one bbc's or several
// bbcs' at once (cdb::RuleCoding). Every (particle, field) rollout runs in one OpenMP loop;
// results are summed per particle in field order, so the fitness is bit-identical for any
// thread count.
//
//   psfc::eval::BatchEvaluator eval(worlds, psfc::cdb::sfcr(), 7, weights);
//   problem.fitness = std::ref(eval);   // matches psfc::pso::BatchFitness
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "psfc/cdb/behaviours.hpp"
#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/rule_coding.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/rollout.hpp"

namespace psfc::eval {

struct BatchOptions {
  int threads = 0;           ///< OpenMP threads; 0 = all available
  RolloutOptions rollout;    ///< robot, reach radius, noise (noise keys: field index, rollout = row)
  cdb::BehaviourParams behaviours;  ///< the four behaviours' parameters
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
  /// (coding().dimension() of them); fills the summed fitness per row.
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                  Eigen::Ref<Eigen::VectorXd> fitness) const;
  /// The same, per field: per_field(row, field) = fitness of that particle on that field.
  void evaluate_fields(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                       Eigen::Ref<Eigen::MatrixXd> per_field) const;
  /// The same, and unreached(row, field) = that particle's targets not reached on that field.
  void evaluate_fields(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::MatrixXd> per_field,
                       Eigen::Ref<Eigen::MatrixXd> unreached) const;

  /// The base table with the coding's rules taken from one particle's codes.
  [[nodiscard]] cdb::RuleTable table_for(const Eigen::Ref<const Eigen::VectorXd>& codes) const;

  const cdb::RuleCoding& coding() const noexcept { return coding_; }
  std::size_t field_count() const noexcept { return worlds_.size(); }
  const Weights& weights() const noexcept { return weights_; }

 private:
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::MatrixXd> per_field,
                Eigen::MatrixXd* unreached) const;

  std::vector<std::shared_ptr<const World>> worlds_;
  cdb::RuleTable base_;
  cdb::RuleCoding coding_;
  Weights weights_;
  BatchOptions options_;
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

}  // namespace psfc::eval
