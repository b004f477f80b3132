// Exhaustive enumeration against a brute-force loop written here: best value, first best point
// in odometer order, tie count, values in order, batching, refusal of huge or continuous spaces.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

#include <psfc/pso/exhaustive.hpp>

namespace pso = psfc::pso;

namespace {

// A fitness of integer points with many exact ties: |x0·x1 − 2| + (x2 mod 2) + 0.5·[x3 == lo3]
// on a mixed box; written per point so the brute force below can call it directly.
double bumpy(const std::vector<long>& x) {
  double f = std::abs(static_cast<double>(x[0] * x[1] - 2));
  f += static_cast<double>(((x[2] % 2) + 2) % 2);
  if (x.size() > 3) f += x[3] == -3 ? 0.5 : 0.0;
  return f;
}

pso::BatchFitness batch_of(double (*f)(const std::vector<long>&), std::size_t* calls = nullptr,
                           std::size_t* widest = nullptr) {
  return [=](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> fit) {
    if (calls) ++*calls;
    if (widest && static_cast<std::size_t>(x.rows()) > *widest) *widest = static_cast<std::size_t>(x.rows());
    std::vector<long> p(static_cast<std::size_t>(x.cols()));
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      for (Eigen::Index c = 0; c < x.cols(); ++c) p[static_cast<std::size_t>(c)] = std::lround(x(r, c));
      fit(r) = f(p);
    }
  };
}

pso::Problem mixed_box(pso::BatchFitness fitness) {
  pso::Problem p;
  p.variables = {{-2, 2, pso::VariableKind::integer},
                 {0, 3, pso::VariableKind::integer},
                 {-1, 1, pso::VariableKind::integer},
                 {-3, -1, pso::VariableKind::integer}};
  p.fitness = std::move(fitness);
  return p;
}

}  // namespace

TEST_CASE("exhaustive: optimum, first best point, tie count and values agree with a brute-force loop") {
  std::size_t calls = 0, widest = 0;
  pso::ExhaustiveOptions options;
  options.batch_size = 7;  // does not divide 5·4·3·3 = 180: the last batch is short
  options.keep_values = true;
  std::size_t progress_calls = 0, last_evaluated = 0;
  options.progress = [&](const pso::ExhaustiveProgress& p) {
    ++progress_calls;
    CHECK(p.evaluated > last_evaluated);
    CHECK(p.total == 180);
    last_evaluated = p.evaluated;
  };
  const pso::Problem problem = mixed_box(batch_of(bumpy, &calls, &widest));
  const pso::ExhaustiveResult r = pso::exhaustive_minimize(problem, options);

  // The brute force: nested loops in the documented order (column 0 slowest).
  double best = std::numeric_limits<double>::infinity();
  std::vector<long> first_best;
  std::size_t ties = 0, k = 0;
  std::vector<double> values;
  for (long a = -2; a <= 2; ++a)
    for (long b = 0; b <= 3; ++b)
      for (long c = -1; c <= 1; ++c)
        for (long d = -3; d <= -1; ++d, ++k) {
          const double f = bumpy({a, b, c, d});
          values.push_back(f);
          if (f < best) {
            best = f;
            first_best = {a, b, c, d};
            ties = 1;
          } else if (f == best) {
            ++ties;
          }
        }
  REQUIRE(k == 180);
  CHECK(r.evaluated == 180);
  CHECK(r.best_fitness == best);
  CHECK(r.best_count == ties);
  CHECK(ties > 1);  // the problem has real ties: x0·x1 = 2 for (1, 2) and (2, 1), x2 even, x3 > -3
  REQUIRE(r.best_position.size() == 4);
  for (int d = 0; d < 4; ++d) CHECK(r.best_position(d) == static_cast<double>(first_best[static_cast<std::size_t>(d)]));
  CHECK(r.values == values);
  CHECK(calls == (180 + 6) / 7);
  CHECK(widest == 7);
  CHECK(progress_calls == calls);
  CHECK(last_evaluated == 180);
}

TEST_CASE("exhaustive: point_index and point_at invert each other in enumeration order") {
  const pso::Problem problem = mixed_box(batch_of(bumpy));
  REQUIRE(pso::point_count(problem) == 180);
  std::size_t k = 0;
  for (long a = -2; a <= 2; ++a)
    for (long b = 0; b <= 3; ++b)
      for (long c = -1; c <= 1; ++c)
        for (long d = -3; d <= -1; ++d, ++k) {
          Eigen::VectorXd p(4);
          p << static_cast<double>(a), static_cast<double>(b), static_cast<double>(c), static_cast<double>(d);
          CHECK(pso::point_index(problem, p) == k);
          CHECK(pso::point_at(problem, k) == p);
        }
  CHECK_THROWS_AS(pso::point_at(problem, 180), std::out_of_range);
  Eigen::VectorXd outside(4);
  outside << 3, 0, 0, -1;
  CHECK_THROWS_AS(pso::point_index(problem, outside), std::invalid_argument);
  Eigen::VectorXd fractional(4);
  fractional << 0.5, 0, 0, -1;
  CHECK_THROWS_AS(pso::point_index(problem, fractional), std::invalid_argument);
}

TEST_CASE("exhaustive: a single best point far from the start and a one-point space") {
  // The optimum is the very last point of the order; batch size larger than the space.
  const auto last = [](const std::vector<long>& x) {
    double f = 0;
    for (long v : x) f += static_cast<double>(1 - v);
    return f;
  };
  pso::ExhaustiveOptions options;
  options.batch_size = 10000;
  const pso::ExhaustiveResult r = pso::exhaustive_minimize(pso::Problem::integer(5, -1, 1, batch_of(last)), options);
  CHECK(r.evaluated == 243);
  CHECK(r.best_fitness == 0.0);
  CHECK(r.best_count == 1);
  CHECK(r.best_position == Eigen::VectorXd::Ones(5));
  CHECK(r.values.empty());  // keep_values off

  const pso::ExhaustiveResult one = pso::exhaustive_minimize(pso::Problem::integer(3, 4, 4, batch_of(last)));
  CHECK(one.evaluated == 1);
  CHECK(one.best_count == 1);
  CHECK(one.best_fitness == -9.0);
}

TEST_CASE("exhaustive: refuses a space beyond the limit, one that overflows, a continuous one") {
  const auto zero = [](const std::vector<long>&) { return 0.0; };
  pso::ExhaustiveOptions options;
  options.max_points = 3 * 3 * 3 * 3 * 3 - 1;  // 242 < 3^5
  std::size_t calls = 0;
  CHECK_THROWS_AS(pso::exhaustive_minimize(pso::Problem::integer(5, -1, 1, batch_of(zero, &calls)), options),
                  std::length_error);
  CHECK(calls == 0);  // refused before any evaluation
  options.max_points = 243;
  CHECK(pso::exhaustive_minimize(pso::Problem::integer(5, -1, 1, batch_of(zero)), options).best_count == 243);
  CHECK_THROWS_AS(pso::point_count(pso::Problem::integer(41, -1, 1, batch_of(zero))), std::length_error);  // 3^41 > 2^64
  CHECK_THROWS_AS(pso::point_count(pso::Problem::box(2, 0.0, 1.0, batch_of(zero))), std::invalid_argument);
  options.batch_size = 0;
  CHECK_THROWS_AS(pso::exhaustive_minimize(pso::Problem::integer(2, -1, 1, batch_of(zero)), options),
                  std::invalid_argument);
}
