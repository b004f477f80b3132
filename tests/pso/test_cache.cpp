// The fitness cache of all-integer problems: the batch function only sees distinct, new rows.
#include <catch2/catch.hpp>

#include <set>

#include "functions.hpp"

using namespace psfc::pso;

namespace {
struct CountingHamming {
  std::set<std::vector<double>> seen;
  std::size_t calls = 0, rows = 0, repeats = 0;
  void operator()(const test::Positions& x, test::Fitness f) {
    ++calls;
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      ++rows;
      std::vector<double> key;
      for (Eigen::Index d = 0; d < x.cols(); ++d) key.push_back(x(i, d));
      if (!seen.insert(key).second) ++repeats;
      double s = 0;
      for (Eigen::Index d = 0; d < x.cols(); ++d) s += std::abs(x(i, d) - (d % 2 ? 1.0 : -1.0));
      f(i) = s;
    }
  }
};
}  // namespace

TEST_CASE("duplicates never reach the batch function and the counters add up") {
  CountingHamming counter;
  Options options;
  options.swarm_size = 30;
  options.seed = 4;
  options.stopping.max_iterations = 60;
  const Result r = minimize(Problem::integer(12, -1, 1, [&](const test::Positions& x, test::Fitness f) { counter(x, f); }),
                            options);
  CHECK(counter.repeats == 0);
  CHECK(counter.rows == r.evaluations);
  CHECK(counter.calls <= 60);
  REQUIRE(r.records.size() == 60);
  for (const auto& rec : r.records) CHECK(rec.evaluations + rec.cache_hits == rec.iteration * 30);
  CHECK(r.cache_hits > 0);  // a converging swarm revisits codes
  CHECK(r.best_fitness == 0.0);
}

TEST_CASE("duplicates inside one iteration are evaluated once") {
  // Every particle injected at the same vector: one row in the first batch, 9 hits.
  CountingHamming counter;
  Options options;
  options.swarm_size = 10;
  options.initial_positions.assign(10, std::vector<double>{1, 0, -1});
  options.stopping.max_iterations = 1;
  const Result r = minimize(Problem::integer(3, -1, 1, [&](const test::Positions& x, test::Fitness f) { counter(x, f); }),
                            options);
  CHECK(counter.calls == 1);
  CHECK(counter.rows == 1);
  CHECK(r.evaluations == 1);
  CHECK(r.cache_hits == 9);
}

TEST_CASE("a small integer space is evaluated once per point, then the run reports it exhausted") {
  // 9 points, 40 particles: the first batches hold every point many times over.
  CountingHamming counter;
  Options options;
  options.swarm_size = 40;
  options.stopping.max_iterations = 2000;
  const Result r = minimize(Problem::integer(2, -1, 1, [&](const test::Positions& x, test::Fitness f) { counter(x, f); }),
                            options);
  CHECK(counter.repeats == 0);
  CHECK(r.evaluations == 9);
  CHECK(counter.rows == 9);
  CHECK(r.cache_hits == r.records.size() * 40 - 9);
  CHECK(r.stop_reason == StopReason::space_exhausted);
}

TEST_CASE("without the cache every particle is evaluated every iteration") {
  CountingHamming counter;
  Options options;
  options.swarm_size = 10;
  options.cache = false;
  options.stopping.max_iterations = 20;
  const Result r = minimize(Problem::integer(3, -1, 1, [&](const test::Positions& x, test::Fitness f) { counter(x, f); }),
                            options);
  CHECK(counter.rows == 200);
  CHECK(r.evaluations == 200);
  CHECK(r.cache_hits == 0);
  CHECK(counter.repeats > 0);
}

TEST_CASE("the evaluation budget counts distinct evaluations and is met exactly") {
  CountingHamming counter;
  Options options;
  options.swarm_size = 16;
  options.stopping.max_evaluations = 100;
  options.stopping.max_iterations = 10000;
  const Result r = minimize(Problem::integer(10, -1, 1, [&](const test::Positions& x, test::Fitness f) { counter(x, f); }),
                            options);
  CHECK(r.stop_reason == StopReason::max_evaluations);
  CHECK(r.evaluations == 100);
  CHECK(counter.rows == 100);
}
