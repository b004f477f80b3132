#include "psfc/eval/batch.hpp"

#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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
  if (options_.behaviours) base_.behaviours = options_.behaviours;
  const cdb::Controller check(base_);  // throws for a bad table or behaviours
}

cdb::RuleTable BatchEvaluator::table_for(const Eigen::Ref<const Eigen::VectorXd>& codes) const {
  const auto length = static_cast<Eigen::Index>(coding_.dimension());
  const auto tuned = static_cast<Eigen::Index>(options_.behaviour_coding.dimension());
  if (codes.size() != length + tuned) {
    throw std::invalid_argument("BatchEvaluator: a particle for bbcs " + coding_.label() + " has " +
                                std::to_string(length) + " codes" +
                                (tuned > 0 ? " and " + std::to_string(tuned) + " behaviour parameters" : std::string()) +
                                ", got " + std::to_string(codes.size()) + " numbers");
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
  cdb::RuleTable table = coding_.decode(base_, std::span<const int>(ints.data(), static_cast<std::size_t>(length)));
  if (tuned > 0) {
    std::vector<double> values(codes.data() + length, codes.data() + length + tuned);
    table.behaviours = options_.behaviour_coding.decode(base_.behaviours.value_or(cdb::BehaviourParams{}), values);
  }
  return table;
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
  std::vector<double> results(static_cast<std::size_t>(rows * fields));
  std::vector<int> missed(unreached != nullptr ? results.size() : 0);
  if (distributor_) {
    distributor_->evaluate(*this, positions, results, missed);
  } else {
    // Controllers first (this may throw), then the parallel loop, which cannot.
    const std::vector<cdb::Controller> controllers = this->controllers(positions);
    const long long work = static_cast<long long>(rows) * static_cast<long long>(fields);
#pragma omp parallel for schedule(dynamic, 1) num_threads(thread_count(options_.threads))
    for (long long k = 0; k < work; ++k) {
      rollout_pair(controllers, static_cast<std::size_t>(k / fields), static_cast<std::size_t>(k % fields),
                   results[static_cast<std::size_t>(k)], missed.empty() ? nullptr : &missed[static_cast<std::size_t>(k)]);
    }
  }
  for (Eigen::Index p = 0; p < rows; ++p) {
    for (Eigen::Index f = 0; f < fields; ++f) {
      per_field(p, f) = results[static_cast<std::size_t>(p * fields + f)];
      if (unreached != nullptr) (*unreached)(p, f) = missed[static_cast<std::size_t>(p * fields + f)];
    }
  }
}

std::vector<cdb::Controller> BatchEvaluator::controllers(const Eigen::Ref<const Eigen::MatrixXd>& positions) const {
  std::vector<cdb::Controller> out;
  out.reserve(static_cast<std::size_t>(positions.rows()));
  for (Eigen::Index p = 0; p < positions.rows(); ++p) {
    out.emplace_back(table_for(positions.row(p).transpose()));
  }
  return out;
}

void BatchEvaluator::rollout_pair(const std::vector<cdb::Controller>& controllers, std::size_t p, std::size_t f,
                                  double& value, int* missed) const {
  RolloutOptions ro = options_.rollout;
  ro.noise.field_index = f;   // noise keyed by the work item, never by the thread
  ro.noise.rollout_index = p;
  const RolloutOutcome outcome = rollout(*worlds_[f], controllers[p], ro);
  value = fitness(outcome, weights_).total;
  if (missed != nullptr) {
    int count = 0;
    for (int t = 0; t < outcome.target_count; ++t) count += outcome.targets[static_cast<std::size_t>(t)].reached ? 0 : 1;
    *missed = count;
  }
}

void BatchEvaluator::evaluate_pairs(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                    std::span<const std::uint32_t> pairs, std::span<double> values,
                                    std::span<int> missed) const {
  const std::size_t fields = worlds_.size();
  const auto work = static_cast<std::size_t>(positions.rows()) * fields;
  if (values.size() != pairs.size() || (!missed.empty() && missed.size() != pairs.size())) {
    throw std::invalid_argument("BatchEvaluator::evaluate_pairs: " + std::to_string(pairs.size()) + " pairs but " +
                                std::to_string(values.size()) + " values and " + std::to_string(missed.size()) +
                                " unreached counts");
  }
  for (const std::uint32_t k : pairs) {
    if (k >= work) {
      throw std::invalid_argument("BatchEvaluator::evaluate_pairs: pair " + std::to_string(k) + " outside the " +
                                  std::to_string(work) + " of this batch");
    }
  }
  const std::vector<cdb::Controller> controllers = this->controllers(positions);
  const long long count = static_cast<long long>(pairs.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(thread_count(options_.threads))
  for (long long i = 0; i < count; ++i) {
    const std::size_t k = pairs[static_cast<std::size_t>(i)];
    rollout_pair(controllers, k / fields, k % fields, values[static_cast<std::size_t>(i)],
                 missed.empty() ? nullptr : &missed[static_cast<std::size_t>(i)]);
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
  std::vector<std::size_t> all(worlds.size());
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = f;
  return evaluate_table(worlds, controller, weights, options, all);
}

std::vector<FieldScore> evaluate_table(const std::vector<std::shared_ptr<const World>>& worlds,
                                       const cdb::Controller& controller, const Weights& weights,
                                       const BatchOptions& options, std::span<const std::size_t> fields) {
  for (const std::size_t f : fields) {
    if (f >= worlds.size()) throw std::invalid_argument("evaluate_table: field " + std::to_string(f) + " of " + std::to_string(worlds.size()));
    if (!worlds[f]) throw std::invalid_argument("evaluate_table: field " + std::to_string(f) + " is null");
  }
  std::vector<RolloutOutcome> outcomes(worlds.size());
  const long long count = static_cast<long long>(fields.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(thread_count(options.threads))
  for (long long i = 0; i < count; ++i) {
    const std::size_t f = fields[static_cast<std::size_t>(i)];
    RolloutOptions ro = options.rollout;
    ro.noise.field_index = static_cast<std::uint64_t>(f);
    ro.noise.rollout_index = 0;
    outcomes[f] = rollout(*worlds[f], controller, ro);
  }
  std::vector<FieldScore> scores(worlds.size());
  for (const std::size_t f : fields) scores[f] = field_score(*worlds[f], outcomes[f], weights);
  return scores;
}

FieldScore field_score(const World& world, const RolloutOutcome& outcome, const Weights& weights) {
  FieldScore score;
  score.field = world.field.name;
  score.outcome = outcome;
  score.terms = fitness(outcome, weights);
  bool all = true;
  for (int i = 0; i < outcome.target_count; ++i) all = all && outcome.targets[static_cast<std::size_t>(i)].reached;
  score.reached_all = all;
  return score;
}

}  // namespace psfc::eval
