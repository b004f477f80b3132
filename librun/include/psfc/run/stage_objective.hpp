// The objective of one stage of an experiment: libpso's batch fitness for the stage's codes
// (one bbc's, or several bbcs' at once), built on psfc::eval::BatchEvaluator:
//
//   objective = A(f_1 .. f_n) + unreached_penalty · Σ_training (targets not reached)
//             + code_penalty · (codes differing from the base table's)
//             + penalty · ( Σ_training max(0, f − f_base)    [unless protect.fields is given]
//                         + Σ_protected max(0, f_p − f_p,ref) )
//
// with f_p,ref the protected field's fitness under the base table, or under protect.against
// when given.
//
// with A the sum of eq. 5 over the training fields (the default), or the sum plus tail_weight ×
// n × the mean of the worst tail_fraction of them (Objective in experiment.hpp). A training field
// repeated under noise_repeats sonar-noise draws counts once per draw.
//
// Exactness shortcut: a field whose base rollout never enters one of the stage's bbcs drives the
// same trajectory whatever those bbcs' codes are (the controller reads only the active bbc's
// rules), so its fitness is the base value and it is not rolled out again. Without sonar noise
// this is exact to the bit; with noise (keyed by rollout), or when the stage tunes behaviour
// parameters, every field is rolled out.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/cdb/rule_coding.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/pso/problem.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/field_source.hpp"

namespace psfc::run {

/// Batch options of a stage: threads, sonar noise (seeded by the stage seed).
eval::BatchOptions batch_options(const Stage& stage, int threads);

/// The search space of a stage: the coding's codes in {-1, 0, 1} (SPEC §4.3: one bbc's particle,
/// or several bbcs' one after the other), scored by `fitness`.
pso::Problem stage_problem(const cdb::RuleCoding& coding, pso::BatchFitness fitness);
inline pso::Problem stage_problem(int bbc, pso::BatchFitness fitness) {
  return stage_problem(cdb::RuleCoding::single(bbc), std::move(fitness));
}
/// The whole space of a stage: its codes, then its behaviour parameters (Stage::behaviours) as
/// continuous variables in their box.
pso::Problem stage_problem(const Stage& stage, pso::BatchFitness fitness);

class StageObjective {
 public:
  /// `protected_worlds` (may be empty) are judged with `protected_weights`; the training fields
  /// are protected too unless `protect_training` is false.
  StageObjective(const Stage& stage, const cdb::RuleTable& base,
                 const std::vector<WorldPtr>& training, const std::vector<WorldPtr>& protected_worlds,
                 const eval::Weights& protected_weights, int threads, bool protect_training = true);

  /// libpso's batch signature (psfc::pso::BatchFitness).
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                  Eigen::Ref<Eigen::VectorXd> fitness) const;

  /// Routes the swarm's batches (not the base rollouts of the constructor, which every process
  /// runs itself) through `distributor`: how an MPI driver spreads them over ranks.
  void set_distributor(const std::shared_ptr<eval::PairDistributor>& distributor) {
    if (training_.evaluator) training_.evaluator->set_distributor(distributor);
    if (protected_.evaluator) protected_.evaluator->set_distributor(distributor);
  }

  /// The base codes' objective (no penalty by construction, unless protect.against is given).
  double base_objective() const noexcept { return base_objective_; }
  /// Fields rolled out per candidate (training, protected) after the shortcut.
  std::size_t rolled_training() const noexcept { return training_index_.size(); }
  std::size_t rolled_protected() const noexcept { return protected_index_.size(); }

 private:
  struct Part {
    std::unique_ptr<eval::BatchEvaluator> evaluator;  // on the rolled-out worlds only
    std::vector<double> base;                         // base fitness per rolled-out world
  };
  double penalty_ = 0.0;
  bool protect_training_ = true;
  Objective objective_;
  std::vector<int> base_codes_;                // for the code penalty
  std::vector<double> training_base_all_;      // base fitness per training world (all)
  std::vector<double> training_base_unreached_;  // base's targets not reached per training world
  std::vector<std::size_t> training_index_;    // training worlds rolled out
  std::vector<std::size_t> protected_index_;   // protected worlds rolled out
  Part training_, protected_;
  double base_objective_ = 0.0;
  mutable Eigen::MatrixXd training_scratch_, training_unreached_, protected_scratch_;
  mutable std::vector<double> values_;  // one row's training values, for the tail aggregate
};

}  // namespace psfc::run
