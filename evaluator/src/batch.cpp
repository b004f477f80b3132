#include "psfc/eval/batch.hpp"

#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include <omp.h>

#include "psfc/cdb/rule_codes.hpp"

namespace psfc::eval {

namespace {

int thread_count(int requested) noexcept { return requested > 0 ? requested : omp_get_max_threads(); }

}  // namespace

BatchEvaluator::BatchEvaluator(std::vector<std::shared_ptr<const World>> worlds, cdb::RuleTable base,
                               cdb::RuleCoding coding, Weights weights, BatchOptions options)
    : worlds_(std::move(worlds)), base_(std::move(base)), coding_(std::move(coding)), weights_(weights), options_(options) {
  if (worlds_.empty()) throw std::invalid_argument("BatchEvaluator: no fields to evaluate on");
  for (std::size_t f = 0; f < worlds_.size(); ++f) {
    if (!worlds_[f]) throw std::invalid_argument("BatchEvaluator: field " + std::to_string(f) + " is null");
  }
  const cdb::Controller check(base_, options_.behaviours);  // throws for a bad table or behaviours
}

cdb::RuleTable BatchEvaluator::table_for(const Eigen::Ref<const Eigen::VectorXd>& codes) const {
  const auto length = static_cast<Eigen::Index>(coding_.dimension());
  if (codes.size() != length) {
    throw std::invalid_argument("BatchEvaluator: a particle for bbcs " + coding_.label() + " has " +
                                std::to_string(length) + " codes, got " + std::to_string(codes.size()));
  }
  std::array<int, 128> ints{};  // the longest coding, all eight bbcs, has 100
  for (Eigen::Index j = 0; j < length; ++j) {
    const double c = codes[j];
    // Decoded codes are integers held as doubles; rounding absorbs any representation slack.
    if (!std::isfinite(c) || c < -1.5 || c > 1.5) {
      throw std::invalid_argument("BatchEvaluator: code " + std::to_string(j) + " is " + std::to_string(c) +
                                  ", expected -1, 0 or 1");
    }
    ints[static_cast<std::size_t>(j)] = static_cast<int>(std::lround(c));
  }
  return coding_.decode(base_, std::span<const int>(ints.data(), static_cast<std::size_t>(length)));
}

void BatchEvaluator::evaluate_fields(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                     Eigen::Ref<Eigen::MatrixXd> per_field) const {
  evaluate(positions, per_field, nullptr);
}

void BatchEvaluator::evaluate_fields(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                     Eigen::Ref<Eigen::MatrixXd> per_field, Eigen::Ref<Eigen::MatrixXd> unreached) const {
  if (unreached.rows() != positions.rows() || unreached.cols() != static_cast<Eigen::Index>(worlds_.size())) {
    throw std::invalid_argument("BatchEvaluator::evaluate_fields: the unreached counts are " + std::to_string(unreached.rows()) +
                                " x " + std::to_string(unreached.cols()) + ", expected one per particle and field");
  }
  Eigen::MatrixXd counts(unreached.rows(), unreached.cols());
  evaluate(positions, per_field, &counts);
  unreached = counts;
}

void BatchEvaluator::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& positions, Eigen::Ref<Eigen::MatrixXd> per_field,
                              Eigen::MatrixXd* unreached) const {
  const Eigen::Index rows = positions.rows();
  const Eigen::Index fields = static_cast<Eigen::Index>(worlds_.size());
  if (per_field.rows() != rows || per_field.cols() != fields) {
    throw std::invalid_argument("BatchEvaluator::evaluate_fields: the output is " + std::to_string(per_field.rows()) +
                                " x " + std::to_string(per_field.cols()) + ", expected " + std::to_string(rows) +
                                " x " + std::to_string(fields));
  }
  // Controllers first (this may throw), then the parallel loop, which cannot.
  std::vector<cdb::Controller> controllers;
  controllers.reserve(static_cast<std::size_t>(rows));
  for (Eigen::Index p = 0; p < rows; ++p) {
    controllers.emplace_back(table_for(positions.row(p).transpose()), options_.behaviours);
  }
  std::vector<double> results(static_cast<std::size_t>(rows * fields));
  std::vector<int> missed(unreached != nullptr ? results.size() : 0);
  const long long work = static_cast<long long>(rows) * static_cast<long long>(fields);
#pragma omp parallel for schedule(dynamic, 1) num_threads(thread_count(options_.threads))
  for (long long k = 0; k < work; ++k) {
    const auto p = static_cast<std::size_t>(k / fields);
    const auto f = static_cast<std::size_t>(k % fields);
    RolloutOptions ro = options_.rollout;
    ro.noise.field_index = f;   // noise keyed by the work item, never by the thread
    ro.noise.rollout_index = p;
    const RolloutOutcome outcome = rollout(*worlds_[f], controllers[p], ro);
    results[static_cast<std::size_t>(k)] = fitness(outcome, weights_).total;
    if (!missed.empty()) {
      int count = 0;
      for (int t = 0; t < outcome.target_count; ++t) count += outcome.targets[static_cast<std::size_t>(t)].reached ? 0 : 1;
      missed[static_cast<std::size_t>(k)] = count;
    }
  }
  for (Eigen::Index p = 0; p < rows; ++p) {
    for (Eigen::Index f = 0; f < fields; ++f) {
      per_field(p, f) = results[static_cast<std::size_t>(p * fields + f)];
      if (unreached != nullptr) (*unreached)(p, f) = missed[static_cast<std::size_t>(p * fields + f)];
    }
  }
}

void BatchEvaluator::operator()(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                Eigen::Ref<Eigen::VectorXd> fitness) const {
  if (fitness.size() != positions.rows()) {
    throw std::invalid_argument("BatchEvaluator: " + std::to_string(positions.rows()) + " particles but " +
                                std::to_string(fitness.size()) + " fitness slots");
  }
  Eigen::MatrixXd per_field(positions.rows(), static_cast<Eigen::Index>(worlds_.size()));
  evaluate_fields(positions, per_field);
  for (Eigen::Index p = 0; p < positions.rows(); ++p) {
    double sum = 0.0;
    for (Eigen::Index f = 0; f < per_field.cols(); ++f) sum += per_field(p, f);  // field order: fixed bits
    fitness[p] = sum;
  }
}

std::vector<FieldScore> evaluate_table(const std::vector<std::shared_ptr<const World>>& worlds,
                                       const cdb::Controller& controller, const Weights& weights,
                                       const BatchOptions& options) {
  for (std::size_t f = 0; f < worlds.size(); ++f) {
    if (!worlds[f]) throw std::invalid_argument("evaluate_table: field " + std::to_string(f) + " is null");
  }
  std::vector<RolloutOutcome> outcomes(worlds.size());
  const long long count = static_cast<long long>(worlds.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(thread_count(options.threads))
  for (long long f = 0; f < count; ++f) {
    RolloutOptions ro = options.rollout;
    ro.noise.field_index = static_cast<std::uint64_t>(f);
    ro.noise.rollout_index = 0;
    outcomes[static_cast<std::size_t>(f)] = rollout(*worlds[static_cast<std::size_t>(f)], controller, ro);
  }
  std::vector<FieldScore> scores(worlds.size());
  for (std::size_t f = 0; f < worlds.size(); ++f) {
    scores[f].field = worlds[f]->field.name;
    scores[f].outcome = outcomes[f];
    scores[f].terms = fitness(outcomes[f], weights);
    bool all = true;
    for (int i = 0; i < outcomes[f].target_count; ++i) all = all && outcomes[f].targets[static_cast<std::size_t>(i)].reached;
    scores[f].reached_all = all;
  }
  return scores;
}

}  // namespace psfc::eval
