// The objective of one stage of an experiment: libpso's batch fitness for one bbc's codes,
// built on psfc::eval::BatchEvaluator (see experiment.hpp Protection):
//
//   objective = Σ_training f + penalty · ( Σ_training max(0, f − f_base)
//                                         + Σ_protected max(0, f_eval − f_eval,base) )
//
// Exactness shortcut: a field whose base rollout never enters the stage's bbc drives the same
// trajectory whatever that bbc's codes are (the controller reads only the active bbc's rules),
// so its fitness is the base value and it is not rolled out again. Without sonar noise this is
// exact to the bit; with noise (keyed by rollout) every field is rolled out.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/pso/problem.hpp"
#include "psfc/run/experiment.hpp"

namespace psfc::run {

using WorldPtr = std::shared_ptr<const eval::World>;

/// Loads each field file once and hands out shared worlds.
class WorldCache {
 public:
  WorldPtr get(const std::filesystem::path& file);
  std::vector<WorldPtr> get(const std::vector<std::filesystem::path>& files);

 private:
  std::map<std::string, WorldPtr> worlds_;
};

/// Batch options of a stage: threads, sonar noise (seeded by the stage seed).
eval::BatchOptions batch_options(const Stage& stage, int threads);

/// The search space of a stage: the bbc's particle, particle_length(bbc) codes in {-1, 0, 1}
/// (SPEC §4.3), scored by `fitness`.
pso::Problem stage_problem(int bbc, pso::BatchFitness fitness);

class StageObjective {
 public:
  /// `protected_worlds` (may be empty) are judged with `protected_weights`.
  StageObjective(const Stage& stage, const cdb::RuleTable& base,
                 const std::vector<WorldPtr>& training, const std::vector<WorldPtr>& protected_worlds,
                 const eval::Weights& protected_weights, int threads);

  /// libpso's batch signature (psfc::pso::BatchFitness).
  void operator()(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                  Eigen::Ref<Eigen::VectorXd> fitness) const;

  /// The base codes' objective (no penalty by construction).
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
  std::vector<double> training_base_all_;      // base fitness per training world (all)
  std::vector<std::size_t> training_index_;    // training worlds rolled out
  std::vector<std::size_t> protected_index_;   // protected worlds rolled out
  Part training_, protected_;
  double base_objective_ = 0.0;
  mutable Eigen::MatrixXd training_scratch_, protected_scratch_;
};

}  // namespace psfc::run
