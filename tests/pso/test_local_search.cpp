// Local search on the swarm's best, Options::local_search_stall (issue 6): off by default and
// then without effect; on, a local-search iteration evaluates exactly the best's one-coordinate
// neighbours, moves the best to the best of them, respects the budget, resumes bit for bit, and
// finishes a search the plain swarm leaves unfinished.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <vector>

#include "functions.hpp"

using namespace psfc::pso;
using nlohmann::json;

namespace {

// Mixed integer ranges: three rule codes and two wider counts.
Problem mixed_ranges(BatchFitness f) {
  Problem p;
  p.variables = {{-1, 1, VariableKind::integer},
                 {-1, 1, VariableKind::integer},
                 {-1, 1, VariableKind::integer},
                 {0, 4, VariableKind::integer},
                 {2, 5, VariableKind::integer}};
  p.fitness = std::move(f);
  return p;
}

// Separable: each coordinate on its own lowers the fitness on its way to the target, so a
// one-coordinate descent reaches the optimum from anywhere; the weights make ties rare.
double separable(const Eigen::Ref<const Eigen::RowVectorXd>& x, const Eigen::VectorXd& target) {
  double f = 0.0;
  for (Eigen::Index d = 0; d < x.size(); ++d) f += static_cast<double>(d + 1) * std::abs(x(d) - target(d));
  return f;
}

Options integer_options(std::uint64_t seed, std::size_t local_search_stall) {
  Options o;
  o.velocity = VelocityRule::inertia;
  o.inertia = InertiaSchedule::sigmoid;
  o.topology = Topology::ring;
  o.swarm_size = 6;
  o.seed = seed;
  o.stopping.max_iterations = 80;
  o.local_search_stall = local_search_stall;
  return o;
}

}  // namespace

TEST_CASE("local_search_stall 0 (the default) leaves the run bit-identical") {
  const Eigen::VectorXd target = (Eigen::VectorXd(5) << 1, -1, 0, 3, 2).finished();
  const auto f = [target](const test::Positions& x, test::Fitness out) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) out(i) = separable(x.row(i), target);
  };
  Options plain = integer_options(4, 0);
  Options off = plain;
  off.local_search_stall = 0;
  Options on = plain;
  on.local_search_stall = 2;
  CHECK(Options{}.local_search_stall == 0);
  const Result a = Swarm(mixed_ranges(f), plain).run(), b = Swarm(mixed_ranges(f), off).run(),
               c = Swarm(mixed_ranges(f), on).run();
  CHECK(test::same_result(a, b));
  CHECK_FALSE(test::same_result(a, c));  // the check can fail: with local search it is another run
}

TEST_CASE("a local-search iteration evaluates the best's one-coordinate neighbours and moves to the best of them") {
  const Eigen::VectorXd target = (Eigen::VectorXd(5) << 1, -1, 0, 3, 2).finished();
  std::vector<Eigen::MatrixXd> batches;
  const auto f = [&](const test::Positions& x, test::Fitness out) {
    batches.emplace_back(x);
    for (Eigen::Index i = 0; i < x.rows(); ++i) out(i) = separable(x.row(i), target);
  };
  Options o = integer_options(11, 1);
  o.cache = false;  // every neighbour reaches the batch function, none is answered by the cache
  Swarm swarm(mixed_ranges(f), o);
  std::size_t local_iterations = 0, improvements = 0;
  while (!swarm.done()) {
    const Eigen::VectorXd best_before = swarm.best().position;
    const double fitness_before = swarm.best().fitness;
    const std::size_t batches_before = batches.size();
    const IterationRecord& r = swarm.step();
    REQUIRE(batches.size() == batches_before + 1);  // one batch per iteration
    const Eigen::MatrixXd& batch = batches.back();
    // Brute force: every vector that differs from the best in exactly one coordinate.
    std::set<std::vector<double>> expected;
    const Problem p = mixed_ranges(f);
    for (std::size_t d = 0; d < 5; ++d)
      for (double v = p.variables[d].lower; v <= p.variables[d].upper; v += 1.0) {
        if (v == best_before(static_cast<Eigen::Index>(d))) continue;
        std::vector<double> row(best_before.data(), best_before.data() + 5);
        row[d] = v;
        expected.insert(row);
      }
    std::set<std::vector<double>> got;
    for (Eigen::Index i = 0; i < batch.rows(); ++i) {
      const Eigen::RowVectorXd row = batch.row(i);
      got.insert(std::vector<double>(row.data(), row.data() + row.size()));
    }
    if (r.iteration == 1 || got != expected) continue;  // a swarm iteration
    ++local_iterations;
    CHECK(batch.rows() == 2 + 2 + 2 + 4 + 3);  // Σ (upper − lower): each other value once
    CHECK(r.inertia == 0.0);                   // no particle moved
    double best_neighbour = fitness_before;
    for (Eigen::Index i = 0; i < batch.rows(); ++i)
      best_neighbour = std::min(best_neighbour, separable(batch.row(i), target));
    CHECK(swarm.best().fitness == best_neighbour);
    if (best_neighbour < fitness_before) {
      ++improvements;
      CHECK(((swarm.best().position - best_before).array() != 0.0).count() == 1);  // one code changed
    }
  }
  CHECK(local_iterations >= 1);
  CHECK(improvements >= 1);
  CHECK(swarm.best().position == target);  // the descent ends at the optimum of a separable function
}

TEST_CASE("local search finishes a separable integer search that the plain swarm leaves unfinished") {
  // 30 codes in {-1, 0, 1}, a small swarm and few iterations: the plain swarm ends some codes
  // short of the optimum; the descent from its best takes each missing code in turn.
  Eigen::VectorXd target(30);
  for (Eigen::Index d = 0; d < 30; ++d) target(d) = static_cast<double>(d % 3) - 1.0;
  const auto f = [target](const test::Positions& x, test::Fitness out) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) out(i) = separable(x.row(i), target);
  };
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    INFO("seed " << seed);
    Options plain = integer_options(seed, 0);
    plain.stopping.max_iterations = 150;
    Options local = plain;
    local.local_search_stall = 3;
    const Result a = minimize(Problem::integer(30, -1, 1, f), plain);
    const Result b = minimize(Problem::integer(30, -1, 1, f), local);
    CHECK(a.best_fitness > 0.0);
    CHECK(b.best_fitness == 0.0);
    CHECK(b.best_position == target);
  }
}

TEST_CASE("local search keeps to the evaluation budget and counts distinct vectors") {
  const Eigen::VectorXd target = (Eigen::VectorXd(5) << 1, -1, 0, 3, 2).finished();
  std::set<std::vector<double>> distinct;
  std::size_t rows = 0;
  const auto f = [&](const test::Positions& x, test::Fitness out) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      ++rows;
      const Eigen::RowVectorXd row = x.row(i);
      distinct.insert(std::vector<double>(row.data(), row.data() + row.size()));
      out(i) = separable(x.row(i), target) + 0.001 * std::sin(row.sum() * 7.0);
    }
  };
  const std::size_t budget = GENERATE(13u, 37u, 100u);
  Options o = integer_options(2, 1);
  o.mutation_probability = 0.2;  // keeps proposing new vectors after the descent (540 in all)
  o.stopping.max_iterations = 0;
  o.stopping.max_evaluations = budget;
  o.stopping.stall_iterations = 400;  // a bound for run(); the budget ends it first
  const Result r = minimize(mixed_ranges(f), o);
  INFO("budget " << budget);
  CHECK(r.evaluations == budget);
  CHECK(rows == budget);  // the cache sends each vector once
  CHECK(distinct.size() == budget);
  CHECK(r.stop_reason == StopReason::max_evaluations);
}

TEST_CASE("local search: save at iteration k and resume equals the uninterrupted run") {
  const Eigen::VectorXd target = (Eigen::VectorXd(5) << 1, -1, 0, 3, 2).finished();
  const auto f = [target](const test::Positions& x, test::Fitness out) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) out(i) = separable(x.row(i), target) + 0.01 * x(i, 3) * x(i, 0);
  };
  Options o = integer_options(7, 1);
  o.mutation_probability = 0.05;
  o.mutation_centre = MutationCentre::personal_best;
  const Problem p = mixed_ranges(f);
  const Result whole = Swarm(p, o).run();
  // Every k: some are saved right after a local-search iteration, mid-descent.
  for (std::size_t k = 1; k < 40; ++k) {
    Swarm first(p, o);
    for (std::size_t i = 0; i < k; ++i) first.step();
    Swarm second = Swarm::from_state(p, o, json::parse(first.state_json().dump()));
    INFO("saved at " << k);
    CHECK(test::same_result(whole, second.run()));
  }
}

TEST_CASE("a local-search state without its flags is refused with the JSON path") {
  const Eigen::VectorXd target = (Eigen::VectorXd(5) << 1, -1, 0, 3, 2).finished();
  const auto f = [target](const test::Positions& x, test::Fitness out) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) out(i) = separable(x.row(i), target);
  };
  const Options o = integer_options(3, 2);
  Swarm swarm(mixed_ranges(f), o);
  swarm.step();
  json state = swarm.state_json();
  REQUIRE(state.contains("local_search"));
  json missing = state;
  missing.erase("local_search");
  CHECK_THROWS_WITH(Swarm::from_state(mixed_ranges(f), o, missing), Catch::Contains("/local_search"));
  json wrong = state;
  wrong["local_search"]["descending"] = 1;
  CHECK_THROWS_WITH(Swarm::from_state(mixed_ranges(f), o, wrong), Catch::Contains("/local_search/descending"));
  // Off, the state has no such key (states saved before the option existed still read).
  CHECK_FALSE(Swarm(mixed_ranges(f), integer_options(3, 0)).state_json().contains("local_search"));
}

TEST_CASE("local search on a mixed problem changes one integer coordinate and keeps the continuous ones") {
  // Two integer codes and one continuous dimension: f = |x0 - 1| + 2 |x1 + 1| + (x2 - 0.3)^2.
  Problem p;
  p.variables = {{-1, 1, VariableKind::integer}, {-1, 1, VariableKind::integer}, {-2, 3, VariableKind::continuous}};
  std::vector<Eigen::MatrixXd> batches;
  p.fitness = [&](const test::Positions& x, test::Fitness f) {
    batches.emplace_back(x);
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      f(i) = std::abs(x(i, 0) - 1.0) + 2.0 * std::abs(x(i, 1) + 1.0) + (x(i, 2) - 0.3) * (x(i, 2) - 0.3);
  };
  Options o = integer_options(5, 1);
  o.swarm_size = 5;  // a swarm batch has 5 rows, a local search 4
  o.stopping.max_iterations = 40;
  Swarm swarm(p, o);
  std::size_t local_iterations = 0;
  while (!swarm.done()) {
    const Eigen::VectorXd best_before = swarm.best().position;
    const std::size_t before = batches.size();
    const IterationRecord& r = swarm.step();
    REQUIRE(batches.size() == before + 1);
    if (r.iteration == 1 || r.inertia != 0.0) continue;  // a swarm iteration
    const Eigen::MatrixXd& batch = batches.back();
    if (batch.rows() != 4) continue;  // Σ (upper − lower) over the two integer dimensions
    ++local_iterations;
    for (Eigen::Index i = 0; i < batch.rows(); ++i) {
      CHECK(batch(i, 2) == best_before(2));  // the continuous coordinate is the best's
      const int changed = (batch(i, 0) != best_before(0)) + (batch(i, 1) != best_before(1));
      CHECK(changed == 1);
    }
  }
  CHECK(local_iterations >= 1);
  CHECK(swarm.best().position(0) == 1.0);
  CHECK(swarm.best().position(1) == -1.0);
}

TEST_CASE("local_search_stall on a problem without an integer dimension is refused") {
  Problem p;
  p.variables = {{-1, 1, VariableKind::continuous}, {-2, 3, VariableKind::continuous}};
  p.fitness = [](const test::Positions& x, test::Fitness f) { f = x.col(0); };
  CHECK_THROWS_WITH(Swarm(p, integer_options(1, 3)), Catch::Contains("local_search_stall"));
}
