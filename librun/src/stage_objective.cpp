#include "psfc/run/stage_objective.hpp"

#include <algorithm>

#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/rule_codes.hpp"

namespace psfc::run {

WorldPtr WorldCache::get(const std::filesystem::path& file) {
  const std::string key = file.lexically_normal().string();
  auto it = worlds_.find(key);
  if (it == worlds_.end()) {
    it = worlds_.emplace(key, std::make_shared<const eval::World>(eval::load_world(file))).first;
  }
  return it->second;
}

std::vector<WorldPtr> WorldCache::get(const std::vector<std::filesystem::path>& files) {
  std::vector<WorldPtr> out;
  out.reserve(files.size());
  for (const auto& f : files) out.push_back(get(f));
  return out;
}

eval::BatchOptions batch_options(const Stage& stage, int threads) {
  eval::BatchOptions o;
  o.threads = threads;
  o.rollout.noise.std_m = stage.sonar_noise_std_m;
  o.rollout.noise.seed = stage.seed;
  return o;
}

pso::Problem stage_problem(int bbc, pso::BatchFitness fitness) {
  return pso::Problem::integer(static_cast<std::size_t>(cdb::particle_length(bbc)), -1, 1, std::move(fitness));
}

namespace {

std::vector<WorldPtr> pick(const std::vector<WorldPtr>& worlds, const std::vector<std::size_t>& index) {
  std::vector<WorldPtr> out;
  for (std::size_t i : index) out.push_back(worlds[i]);
  return out;
}

// Which worlds must be rolled out per candidate: those whose base rollout enters the bbc (all
// of them when the sonars are noisy: the noise then differs per candidate).
std::vector<std::size_t> visited(const std::vector<eval::FieldScore>& base_scores, int bbc, bool noisy) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < base_scores.size(); ++i) {
    if (noisy || base_scores[i].outcome.steps_per_bbc[static_cast<std::size_t>(bbc)] > 0) out.push_back(i);
  }
  return out;
}

}  // namespace

StageObjective::StageObjective(const Stage& stage, const cdb::RuleTable& base,
                               const std::vector<WorldPtr>& training,
                               const std::vector<WorldPtr>& protected_worlds,
                               const eval::Weights& protected_weights, int threads)
    : penalty_(stage.protect.penalty) {
  const eval::BatchOptions options = batch_options(stage, threads);
  const bool noisy = stage.sonar_noise_std_m > 0.0;
  const cdb::Controller base_controller(base, options.behaviours);
  const std::vector<int> base_codes_int =
      cdb::particle_from_bbc_rules(stage.bbc, base.bbcs[static_cast<std::size_t>(stage.bbc)]);
  Eigen::MatrixXd base_codes(1, static_cast<Eigen::Index>(base_codes_int.size()));
  for (std::size_t i = 0; i < base_codes_int.size(); ++i) base_codes(0, static_cast<Eigen::Index>(i)) = base_codes_int[i];

  const auto training_scores = eval::evaluate_table(training, base_controller, stage.weights, options);
  training_base_all_.resize(training.size());
  for (std::size_t i = 0; i < training.size(); ++i) training_base_all_[i] = training_scores[i].terms.total;
  training_index_ = visited(training_scores, stage.bbc, noisy);
  if (!training_index_.empty()) {
    training_.evaluator = std::make_unique<eval::BatchEvaluator>(pick(training, training_index_), base,
                                                                 stage.bbc, stage.weights, options);
    Eigen::MatrixXd per_field(1, static_cast<Eigen::Index>(training_index_.size()));
    training_.evaluator->evaluate_fields(base_codes, per_field);
    for (std::size_t k = 0; k < training_index_.size(); ++k) {
      training_base_all_[training_index_[k]] = per_field(0, static_cast<Eigen::Index>(k));
    }
  }
  if (penalty_ > 0.0 && !protected_worlds.empty()) {
    const auto scores = eval::evaluate_table(protected_worlds, base_controller, protected_weights, options);
    protected_index_ = visited(scores, stage.bbc, noisy);
    if (!protected_index_.empty()) {
      protected_.evaluator = std::make_unique<eval::BatchEvaluator>(
          pick(protected_worlds, protected_index_), base, stage.bbc, protected_weights, options);
      Eigen::MatrixXd per_field(1, static_cast<Eigen::Index>(protected_index_.size()));
      protected_.evaluator->evaluate_fields(base_codes, per_field);
      protected_.base.assign(per_field.data(), per_field.data() + per_field.size());
    }
  }
  base_objective_ = 0.0;
  for (double v : training_base_all_) base_objective_ += v;
}

void StageObjective::operator()(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                Eigen::Ref<Eigen::VectorXd> fitness) const {
  const Eigen::Index rows = positions.rows();
  if (training_.evaluator) {
    training_scratch_.resize(rows, static_cast<Eigen::Index>(training_index_.size()));
    training_.evaluator->evaluate_fields(positions, training_scratch_);
  }
  if (protected_.evaluator) {
    protected_scratch_.resize(rows, static_cast<Eigen::Index>(protected_index_.size()));
    protected_.evaluator->evaluate_fields(positions, protected_scratch_);
  }
  for (Eigen::Index r = 0; r < rows; ++r) {
    double total = 0.0, lost = 0.0;
    std::size_t k = 0;  // next rolled-out training world
    for (std::size_t j = 0; j < training_base_all_.size(); ++j) {
      double v = training_base_all_[j];
      if (k < training_index_.size() && training_index_[k] == j) v = training_scratch_(r, static_cast<Eigen::Index>(k++));
      total += v;
      lost += std::max(0.0, v - training_base_all_[j]);
    }
    for (std::size_t p = 0; p < protected_index_.size(); ++p) {
      lost += std::max(0.0, protected_scratch_(r, static_cast<Eigen::Index>(p)) - protected_.base[p]);
    }
    fitness(r) = penalty_ > 0.0 ? total + penalty_ * lost : total;
  }
}

}  // namespace psfc::run
