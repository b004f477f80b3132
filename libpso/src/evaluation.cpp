#include "evaluation.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

namespace psfc::pso::detail {

BatchEvaluation::BatchEvaluation(const Problem& problem, const Options& options, std::size_t batch_rows)
    : dimension_(problem.dimension()), budget_(options.stopping.max_evaluations) {
  if (!options.cache || !problem.all_integer()) return;
  cache_.emplace(dimension_, batch_rows);
  space_size_ = 1.0;
  for (const Variable& v : problem.variables) space_size_ *= v.upper - v.lower + 1.0;
}

std::size_t BatchEvaluation::evaluate(const BatchFitness& batch_fitness, const Eigen::MatrixXd& candidates,
                                      std::size_t count, Eigen::VectorXd& fitness, std::vector<char>& evaluated) {
  // Saturated: a restored state may claim more evaluations than the budget.
  const std::size_t remaining =
      budget_ > 0 ? budget_ - std::min(budget_, evaluations_) : static_cast<std::size_t>(-1);
  std::size_t m = 0;
  if (cache_) {
    const auto rows = static_cast<Eigen::Index>(count);
    const FitnessCache::Counts counts =
        cache_->evaluate(batch_fitness, candidates.topRows(rows), fitness.head(rows), remaining, evaluated);
    m = counts.evaluated;
    cache_hits_ += counts.hits;
  } else {
    m = std::min(count, remaining);
    const auto rows = static_cast<Eigen::Index>(m);
    if (rows == candidates.rows()) {
      batch_fitness(candidates, fitness);
    } else {
      batch_fitness(candidates.topRows(rows), fitness.head(rows));
    }
    for (std::size_t i = 0; i < count; ++i) evaluated[i] = i < m;
  }
  evaluations_ += m;
  return m;
}

void BatchEvaluation::write_state(nlohmann::json& state) const {
  state["evaluations"] = evaluations_;
  state["cache_hits"] = cache_hits_;
  nlohmann::json cache = nlohmann::json::array();
  if (cache_)
    for (const auto& [key, value] : cache_->entries()) cache.push_back({{"position", key}, {"fitness", number_json(value)}});
  state["cache"] = std::move(cache);
}

void BatchEvaluation::read_state(const StateReader& in, const nlohmann::json& state) {
  evaluations_ = in.count(in.member(state, "", "evaluations"), "/evaluations");
  cache_hits_ = in.count(in.member(state, "", "cache_hits"), "/cache_hits");
  const nlohmann::json& cache = in.member(state, "", "cache");
  if (!cache.is_array()) in.fail("/cache", "expected an array of {position, fitness}");
  if (cache_) cache_->clear();
  for (std::size_t e = 0; e < cache.size(); ++e) {
    const std::string path = "/cache/" + std::to_string(e);
    const nlohmann::json& key = in.array(in.member(cache[e], path, "position"), path + "/position", dimension_);
    FitnessCache::Key k(dimension_);
    for (std::size_t d = 0; d < dimension_; ++d) {
      if (!key[d].is_number_integer()) in.fail(path + "/position/" + std::to_string(d), "expected an integer");
      k[d] = key[d].get<std::int64_t>();
    }
    const double value = in.number(in.member(cache[e], path, "fitness"), path + "/fitness");
    if (cache_) cache_->insert(std::move(k), value);
  }
  if (!cache_ && !cache.empty()) in.fail("/cache", "expected an empty cache (the problem is not cached)");
}

}  // namespace psfc::pso::detail
