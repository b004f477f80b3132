// FitnessCache on its own: each distinct vector reaches the batch fitness once, in the order of
// its first row; repeats and known vectors are hits; a limit of new rows cuts the rest.
#include <catch2/catch.hpp>

#include <array>
#include <initializer_list>
#include <stdexcept>
#include <vector>

#include <psfc/pso/pso.hpp>

using namespace psfc::pso;

namespace {

// Scores a row as 100·x0 + 10·x1 + x2 and keeps every row it was given, in order.
struct Recorder {
  std::vector<std::vector<double>> rows;
  BatchFitness fitness() {
    return [this](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
      for (Eigen::Index i = 0; i < x.rows(); ++i) {
        rows.push_back({x(i, 0), x(i, 1), x(i, 2)});
        f(i) = 100.0 * x(i, 0) + 10.0 * x(i, 1) + x(i, 2);
      }
    };
  }
};

Eigen::MatrixXd batch(std::initializer_list<std::array<double, 3>> rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), 3);
  Eigen::Index i = 0;
  for (const auto& r : rows) m.row(i++) << r[0], r[1], r[2];
  return m;
}

}  // namespace

TEST_CASE("fitness cache: each distinct vector is scored once, new ones in order of first appearance") {
  Recorder rec;
  FitnessCache cache(3, 4);
  Eigen::VectorXd values(5);
  const auto first = cache.evaluate(rec.fitness(), batch({{1, 2, 3}, {0, 0, 1}, {1, 2, 3}, {2, 0, 0}, {0, 0, 1}}), values);
  CHECK(first.evaluated == 3);
  CHECK(first.hits == 2);  // the repeats within the batch
  CHECK(rec.rows == std::vector<std::vector<double>>{{1, 2, 3}, {0, 0, 1}, {2, 0, 0}});
  CHECK(values(0) == 123.0);
  CHECK(values(1) == 1.0);
  CHECK(values(2) == 123.0);
  CHECK(values(3) == 200.0);
  CHECK(values(4) == 1.0);
  CHECK(cache.size() == 3);

  Eigen::VectorXd more(3);
  const auto second = cache.evaluate(rec.fitness(), batch({{2, 0, 0}, {3, 3, 3}, {1, 2, 3}}), more);
  CHECK(second.evaluated == 1);
  CHECK(second.hits == 2);
  CHECK(rec.rows.size() == 4);
  CHECK(more(1) == 333.0);
  CHECK(more(2) == 123.0);
  CHECK(cache.entries().begin()->first == FitnessCache::Key{0, 0, 1});  // lexicographic order
}

TEST_CASE("fitness cache: at most new_limit new vectors, the rest are not evaluated and keep their values") {
  Recorder rec;
  FitnessCache cache(3);
  Eigen::VectorXd values = Eigen::VectorXd::Constant(4, -7.0);
  std::vector<char> evaluated(4, 9);
  (void)cache.evaluate(rec.fitness(), batch({{0, 0, 5}}), values.head(1));
  values(0) = -7.0;
  const auto counts =
      cache.evaluate(rec.fitness(), batch({{1, 0, 0}, {0, 0, 5}, {1, 0, 0}, {2, 0, 0}}), values, 1, evaluated);
  CHECK(counts.evaluated == 1);
  CHECK(counts.hits == 2);  // the known vector and the repeat of the new one
  CHECK(evaluated == std::vector<char>{1, 1, 1, 0});
  CHECK(values(0) == 100.0);
  CHECK(values(1) == 5.0);
  CHECK(values(2) == 100.0);
  CHECK(values(3) == -7.0);
  CHECK(cache.size() == 2);
  CHECK(cache.evaluate(rec.fitness(), batch({{2, 0, 0}}), values.head(1), 0, evaluated).evaluated == 0);
  CHECK(evaluated[0] == 0);
}

TEST_CASE("fitness cache: restored entries answer without scoring, misuse is refused") {
  Recorder rec;
  FitnessCache cache(3);
  cache.insert({4, 4, 4}, 0.5);
  cache.insert({4, 4, 4}, 9.0);  // known: keeps its value
  Eigen::VectorXd values(1);
  const auto counts = cache.evaluate(rec.fitness(), batch({{4, 4, 4}}), values);
  CHECK(counts.evaluated == 0);
  CHECK(counts.hits == 1);
  CHECK(values(0) == 0.5);
  CHECK(rec.rows.empty());
  std::vector<char> short_flags(0);
  CHECK_THROWS_AS(cache.evaluate(rec.fitness(), batch({{1, 1, 1}}), values, 5, short_flags), std::invalid_argument);
  Eigen::MatrixXd two_columns(1, 2);
  two_columns << 1, 1;
  CHECK_THROWS_AS(cache.evaluate(rec.fitness(), two_columns, values), std::invalid_argument);
  cache.clear();
  CHECK(cache.size() == 0);
}
