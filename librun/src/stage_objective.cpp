#include "psfc/run/stage_objective.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/rule_codes.hpp"

namespace psfc::run {

eval::BatchOptions batch_options(const Stage& stage, int threads) {
  eval::BatchOptions o;
  o.threads = threads;
  o.rollout.noise.std_m = stage.sonar_noise_std_m;
  o.rollout.noise.seed = stage.seed;
  o.behaviour_coding = stage.behaviours;
  return o;
}

pso::Problem stage_problem(const cdb::RuleCoding& coding, pso::BatchFitness fitness) {
  return pso::Problem::integer(coding.dimension(), -1, 1, std::move(fitness));
}

pso::Problem stage_problem(const Stage& stage, pso::BatchFitness fitness) {
  pso::Problem problem = stage_problem(stage.coding, std::move(fitness));
  for (const auto& [lower, upper] : stage.behaviours.bounds()) {
    problem.variables.push_back({lower, upper, pso::VariableKind::continuous});
  }
  return problem;
}

namespace {

std::vector<WorldPtr> pick(const std::vector<WorldPtr>& worlds, const std::vector<std::size_t>& index) {
  std::vector<WorldPtr> out;
  for (std::size_t i : index) out.push_back(worlds[i]);
  return out;
}

// Which worlds must be rolled out per candidate: those whose base rollout enters one of the
// coding's bbcs (all of them when the sonars are noisy, the noise then differing per candidate,
// or when the behaviours are tuned, which changes every rollout).
std::vector<std::size_t> visited(const std::vector<eval::FieldScore>& base_scores, const cdb::RuleCoding& coding,
                                 bool every) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < base_scores.size(); ++i) {
    bool enters = every;
    for (const int bbc : coding.bbcs()) enters = enters || base_scores[i].outcome.steps_per_bbc[static_cast<std::size_t>(bbc)] > 0;
    if (enters) out.push_back(i);
  }
  return out;
}

int unreached_targets(const eval::RolloutOutcome& outcome) {
  int count = 0;
  for (int t = 0; t < outcome.target_count; ++t) count += outcome.targets[static_cast<std::size_t>(t)].reached ? 0 : 1;
  return count;
}

// Each training world once per noise draw: the copies sit at different field indices, which key
// their noise apart.
std::vector<WorldPtr> repeated(const std::vector<WorldPtr>& worlds, std::size_t times) {
  std::vector<WorldPtr> out;
  for (std::size_t k = 0; k < times; ++k) out.insert(out.end(), worlds.begin(), worlds.end());
  return out;
}

}  // namespace

StageObjective::StageObjective(const Stage& stage, const cdb::RuleTable& base,
                               const std::vector<WorldPtr>& training_fields,
                               const std::vector<WorldPtr>& protected_worlds,
                               const eval::Weights& protected_weights, int threads, bool protect_training)
    : penalty_(stage.protect.penalty), protect_training_(protect_training), objective_(stage.objective) {
  const eval::BatchOptions options = batch_options(stage, threads);
  // Sonar noise differs per candidate, tuned behaviours change every trajectory: no shortcut.
  const bool every_field = stage.sonar_noise_std_m > 0.0 || !stage.behaviours.empty();
  const std::vector<WorldPtr> training = repeated(training_fields, stage.noise_repeats);
  base_codes_ = stage.coding.encode(base);
  // The base as the search sees it: codes, then its behaviour parameters clamped to the box
  // (what particle 0 holds), so "never worse than the base" compares with what it can hold.
  const std::vector<double> base_point = base_position(stage, base);
  Eigen::MatrixXd base_codes(1, static_cast<Eigen::Index>(base_point.size()));
  for (std::size_t i = 0; i < base_point.size(); ++i) base_codes(0, static_cast<Eigen::Index>(i)) = base_point[i];
  cdb::RuleTable base_table = base;
  if (!stage.behaviours.empty()) {
    base_table.behaviours =
        stage.behaviours.decode(base.behaviours.value_or(cdb::BehaviourParams{}),
                                std::span<const double>(base_point.data() + base_codes_.size(), stage.behaviours.dimension()));
  }
  const cdb::Controller base_controller(base_table);

  const auto training_scores = eval::evaluate_table(training, base_controller, stage.weights, options);
  training_base_all_.resize(training.size());
  training_base_unreached_.resize(training.size());
  for (std::size_t i = 0; i < training.size(); ++i) {
    training_base_all_[i] = training_scores[i].terms.total;
    training_base_unreached_[i] = unreached_targets(training_scores[i].outcome);
  }
  training_index_ = visited(training_scores, stage.coding, every_field);
  if (!training_index_.empty()) {
    training_.evaluator = std::make_unique<eval::BatchEvaluator>(pick(training, training_index_), base,
                                                                 stage.coding, stage.weights, options);
    Eigen::MatrixXd per_field(1, static_cast<Eigen::Index>(training_index_.size()));
    training_.evaluator->evaluate_fields(base_codes, per_field);
    for (std::size_t k = 0; k < training_index_.size(); ++k) {
      training_base_all_[training_index_[k]] = per_field(0, static_cast<Eigen::Index>(k));
    }
  }
  if (penalty_ > 0.0 && !protected_worlds.empty()) {
    if (stage.protect.against) {
      // Compared with another table: the shortcut (a field's value is the base's) no longer
      // gives the compared value, so every protected field is rolled out.
      const cdb::Controller reference(*stage.protect.against);
      const auto scores = eval::evaluate_table(protected_worlds, reference, protected_weights, options);
      for (std::size_t i = 0; i < scores.size(); ++i) {
        protected_index_.push_back(i);
        protected_.base.push_back(scores[i].terms.total);
      }
      protected_.evaluator = std::make_unique<eval::BatchEvaluator>(protected_worlds, base, stage.coding,
                                                                    protected_weights, options);
    } else {
      const auto scores = eval::evaluate_table(protected_worlds, base_controller, protected_weights, options);
      protected_index_ = visited(scores, stage.coding, every_field);
      if (!protected_index_.empty()) {
        protected_.evaluator = std::make_unique<eval::BatchEvaluator>(
            pick(protected_worlds, protected_index_), base, stage.coding, protected_weights, options);
        Eigen::MatrixXd per_field(1, static_cast<Eigen::Index>(protected_index_.size()));
        protected_.evaluator->evaluate_fields(base_codes, per_field);
        protected_.base.assign(per_field.data(), per_field.data() + per_field.size());
      }
    }
  }
  Eigen::VectorXd base_value(1);
  (*this)(base_codes, base_value);
  base_objective_ = base_value(0);
}

void StageObjective::operator()(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                Eigen::Ref<Eigen::VectorXd> fitness) const {
  const Eigen::Index rows = positions.rows();
  const bool count_unreached = objective_.unreached_penalty > 0.0;
  if (training_.evaluator) {
    training_scratch_.resize(rows, static_cast<Eigen::Index>(training_index_.size()));
    if (count_unreached) {
      training_unreached_.resize(rows, static_cast<Eigen::Index>(training_index_.size()));
      training_.evaluator->evaluate_fields(positions, training_scratch_, training_unreached_);
    } else {
      training_.evaluator->evaluate_fields(positions, training_scratch_);
    }
  }
  if (protected_.evaluator) {
    protected_scratch_.resize(rows, static_cast<Eigen::Index>(protected_index_.size()));
    protected_.evaluator->evaluate_fields(positions, protected_scratch_);
  }
  const bool tail = objective_.aggregate == Objective::Aggregate::tail;
  for (Eigen::Index r = 0; r < rows; ++r) {
    double total = 0.0, lost = 0.0, unreached = 0.0;
    values_.clear();
    std::size_t k = 0;  // next rolled-out training world
    for (std::size_t j = 0; j < training_base_all_.size(); ++j) {
      double v = training_base_all_[j];
      double missed = training_base_unreached_[j];
      if (k < training_index_.size() && training_index_[k] == j) {
        if (count_unreached) missed = training_unreached_(r, static_cast<Eigen::Index>(k));
        v = training_scratch_(r, static_cast<Eigen::Index>(k++));
      }
      total += v;
      unreached += missed;
      if (protect_training_) lost += std::max(0.0, v - training_base_all_[j]);
      if (tail) values_.push_back(v);
    }
    for (std::size_t p = 0; p < protected_index_.size(); ++p) {
      lost += std::max(0.0, protected_scratch_(r, static_cast<Eigen::Index>(p)) - protected_.base[p]);
    }
    if (tail && !values_.empty()) {
      // The worst ceil(fraction · n) fields; their mean, times n so that the term is on the scale
      // of the sum.
      const auto n = values_.size();
      const auto m = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(objective_.tail_fraction * static_cast<double>(n))));
      std::partial_sort(values_.begin(), values_.begin() + static_cast<std::ptrdiff_t>(m), values_.end(), std::greater<>());
      double worst = 0.0;
      for (std::size_t i = 0; i < m; ++i) worst += values_[i];
      total += objective_.tail_weight * static_cast<double>(n) * (worst / static_cast<double>(m));
    }
    if (count_unreached) total += objective_.unreached_penalty * unreached;
    if (objective_.code_penalty > 0.0) {
      int differing = 0;
      for (std::size_t d = 0; d < base_codes_.size(); ++d) {
        differing += positions(r, static_cast<Eigen::Index>(d)) != static_cast<double>(base_codes_[d]);
      }
      total += objective_.code_penalty * differing;
    }
    fitness(r) = penalty_ > 0.0 ? total + penalty_ * lost : total;
  }
}

}  // namespace psfc::run
