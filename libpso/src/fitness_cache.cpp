#include "psfc/pso/fitness_cache.hpp"

#include <stdexcept>
#include <string>

namespace psfc::pso {
namespace {

// row_[i] for a row that is not in this call's batch.
constexpr std::ptrdiff_t kKnown = -1;      // answered from the entries
constexpr std::ptrdiff_t kOverLimit = -2;  // a new vector beyond new_limit: not evaluated

}  // namespace

FitnessCache::FitnessCache(std::size_t dimension, std::size_t batch_rows) : dimension_(dimension), key_(dimension, 0) {
  reserve_rows(batch_rows);
}

void FitnessCache::reserve_rows(std::size_t rows) {
  if (rows <= row_.size()) return;
  batch_.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(dimension_));
  batch_values_.resize(static_cast<Eigen::Index>(rows));
  row_.assign(rows, 0);
}

FitnessCache::Counts FitnessCache::evaluate(const BatchFitness& fitness, const Eigen::Ref<const Eigen::MatrixXd>& rows,
                                            Eigen::Ref<Eigen::VectorXd> values) {
  return evaluate_rows(fitness, rows, values, static_cast<std::size_t>(-1), nullptr);
}

FitnessCache::Counts FitnessCache::evaluate(const BatchFitness& fitness, const Eigen::Ref<const Eigen::MatrixXd>& rows,
                                            Eigen::Ref<Eigen::VectorXd> values, std::size_t new_limit,
                                            std::vector<char>& evaluated) {
  if (evaluated.size() < static_cast<std::size_t>(rows.rows()))
    throw std::invalid_argument("pso::FitnessCache::evaluate: `evaluated` holds " + std::to_string(evaluated.size()) +
                                " entries for " + std::to_string(rows.rows()) + " rows");
  return evaluate_rows(fitness, rows, values, new_limit, evaluated.data());
}

FitnessCache::Counts FitnessCache::evaluate_rows(const BatchFitness& fitness,
                                                 const Eigen::Ref<const Eigen::MatrixXd>& rows,
                                                 Eigen::Ref<Eigen::VectorXd> values, std::size_t new_limit,
                                                 char* evaluated) {
  if (static_cast<std::size_t>(rows.cols()) != dimension_)
    throw std::invalid_argument("pso::FitnessCache::evaluate: rows of " + std::to_string(rows.cols()) +
                                " values, the cache holds vectors of " + std::to_string(dimension_));
  const auto count = static_cast<std::size_t>(rows.rows());
  reserve_rows(count);
  std::size_t m = 0;  // distinct new rows so far, in batch_
  for (std::size_t i = 0; i < count; ++i) {
    const auto r_i = static_cast<Eigen::Index>(i);
    for (std::size_t d = 0; d < dimension_; ++d) key_[d] = static_cast<std::int64_t>(rows(r_i, static_cast<Eigen::Index>(d)));
    if (const auto hit = entries_.find(key_); hit != entries_.end()) {
      row_[i] = kKnown;
      values(r_i) = hit->second;
      continue;
    }
    std::ptrdiff_t row = -1;
    for (std::size_t r = 0; r < m && row < 0; ++r)
      if (batch_.row(static_cast<Eigen::Index>(r)) == rows.row(r_i)) row = static_cast<std::ptrdiff_t>(r);
    if (row < 0) {
      if (m >= new_limit) {
        row_[i] = kOverLimit;
        continue;
      }
      batch_.row(static_cast<Eigen::Index>(m)) = rows.row(r_i);
      row = static_cast<std::ptrdiff_t>(m++);
    }
    row_[i] = row;
  }
  Counts counts;
  counts.evaluated = m;
  if (m > 0) {
    const auto new_rows = static_cast<Eigen::Index>(m);
    fitness(batch_.topRows(new_rows), batch_values_.head(new_rows));
    for (std::size_t r = 0; r < m; ++r) {
      for (std::size_t d = 0; d < dimension_; ++d)
        key_[d] = static_cast<std::int64_t>(batch_(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(d)));
      entries_.emplace(key_, batch_values_(static_cast<Eigen::Index>(r)));
    }
  }
  std::size_t new_rows_seen = 0;  // the first row of each batch row is its evaluation, the rest hits
  for (std::size_t i = 0; i < count; ++i) {
    const std::ptrdiff_t row = row_[i];
    if (evaluated != nullptr) evaluated[i] = row != kOverLimit;
    if (row == kKnown) {
      ++counts.hits;
    } else if (row >= 0) {
      values(static_cast<Eigen::Index>(i)) = batch_values_(row);
      if (static_cast<std::size_t>(row) == new_rows_seen)
        ++new_rows_seen;  // batch rows are numbered in order of first appearance
      else
        ++counts.hits;
    }
  }
  return counts;
}

}  // namespace psfc::pso
