// Each stopping criterion stops where it should and says so.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "functions.hpp"

using namespace psfc::pso;

namespace {
Problem sphere() { return Problem::box(5, -10, 10, test::shifted_sphere(test::shift(5, 10))); }
}  // namespace

TEST_CASE("max_iterations stops after exactly that many iterations") {
  Options o;
  o.stopping.max_iterations = 17;
  const Result r = minimize(sphere(), o);
  CHECK(r.stop_reason == StopReason::max_iterations);
  CHECK(r.records.size() == 17);
  CHECK(r.records.back().iteration == 17);
  CHECK(r.evaluations == 17 * o.swarm_size);
}

TEST_CASE("max_evaluations stops at the budget, cutting the last batch") {
  std::size_t rows = 0;
  Problem p = sphere();
  const auto inner = p.fitness;
  p.fitness = [&](const test::Positions& x, test::Fitness f) {
    rows += static_cast<std::size_t>(x.rows());
    inner(x, f);
  };
  Options o;
  o.stopping.max_evaluations = 1010;  // 25 full batches of 40, then 10
  const Result r = minimize(p, o);
  CHECK(r.stop_reason == StopReason::max_evaluations);
  CHECK(r.evaluations == 1010);
  CHECK(rows == 1010);
  CHECK(r.records.size() == 26);
}

TEST_CASE("target_fitness stops at the first iteration that reaches it") {
  Options o;
  o.stopping.target_fitness = 1e-3;
  o.stopping.max_iterations = 100000;
  const Result r = minimize(sphere(), o);
  CHECK(r.stop_reason == StopReason::target_fitness);
  REQUIRE(r.records.size() >= 2);
  CHECK(r.records.back().best <= 1e-3);
  CHECK(r.records[r.records.size() - 2].best > 1e-3);
}

TEST_CASE("stall_iterations stops after that many iterations without improvement") {
  Options o;
  o.stopping.stall_iterations = 5;
  o.stopping.max_iterations = 1000;
  // A flat fitness: the first iteration improves on +inf, no later one can.
  const Result r = minimize(Problem::box(3, 0, 1, [](const test::Positions&, test::Fitness f) { f.setConstant(1.0); }), o);
  CHECK(r.stop_reason == StopReason::stall);
  CHECK(r.records.size() == 6);
  // On a real problem the stall counter resets on every improvement.
  const Result s = minimize(sphere(), o);
  CHECK(s.stop_reason == StopReason::stall);
  const auto& rec = s.records;
  REQUIRE(rec.size() > 6);
  for (std::size_t k = rec.size() - 5; k < rec.size(); ++k) CHECK(rec[k].best == rec[rec.size() - 6].best);
  CHECK(rec[rec.size() - 6].best < rec[rec.size() - 7].best);
}

TEST_CASE("wall_time_s stops after the first iteration past the time") {
  Options o;
  o.stopping.wall_time_s = 0.05;
  Problem p = sphere();
  const auto inner = p.fitness;
  p.fitness = [&](const test::Positions& x, test::Fitness f) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    inner(x, f);
  };
  const Result r = minimize(p, o);
  CHECK(r.stop_reason == StopReason::wall_time);
  REQUIRE(r.records.size() >= 2);
  CHECK(r.records.back().elapsed_s >= 0.05);
  CHECK(r.records[r.records.size() - 2].elapsed_s < 0.05);
}

TEST_CASE("the observer sees every record and can stop the run") {
  Options o;
  o.stopping.max_iterations = 100;
  std::vector<std::size_t> seen;
  const Result r = minimize(sphere(), o, [&](const IterationRecord& rec) {
    seen.push_back(rec.iteration);
    return rec.iteration < 7;
  });
  CHECK(r.stop_reason == StopReason::callback);
  CHECK(r.records.size() == 7);
  CHECK(seen == std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7});
  CHECK(to_string(r.stop_reason) == "callback");
}

TEST_CASE("records are consistent: best never rises, counters grow, diversity in [0, 1]") {
  Options o;
  o.stopping.max_iterations = 200;
  const Result r = minimize(sphere(), o);
  for (std::size_t k = 0; k < r.records.size(); ++k) {
    const auto& rec = r.records[k];
    CHECK(rec.diversity >= 0.0);
    CHECK(rec.diversity <= 1.0);
    CHECK(rec.mean >= rec.best);
    if (k > 0) {
      CHECK(rec.best <= r.records[k - 1].best);
      CHECK(rec.evaluations > r.records[k - 1].evaluations);
    }
  }
  CHECK(r.records.back().diversity < 0.01 * r.records.front().diversity);  // the swarm contracts
}

TEST_CASE("a run that nothing could end is refused, and a finished swarm does not step") {
  CHECK_THROWS_AS(minimize(sphere(), Options{}), std::invalid_argument);
  Options cached_budget_only;
  cached_budget_only.stopping.max_evaluations = 10;
  CHECK_THROWS_AS(minimize(Problem::integer(3, -1, 1, [](const test::Positions&, test::Fitness f) { f.setZero(); }),
                           cached_budget_only),
                  std::invalid_argument);
  Options o;
  o.stopping.max_iterations = 2;
  Swarm s(sphere(), o);
  s.run();
  CHECK(s.done());
  CHECK_THROWS_AS(s.step(), std::logic_error);
}
