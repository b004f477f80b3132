// Convergence on shifted test functions (issue 2): real optima, reached.
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "functions.hpp"

using namespace psfc::pso;

TEST_CASE("default options take the shifted 10-D sphere below 1e-8 within 20,000 evaluations") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Options options;  // defaults
    options.seed = seed;
    options.stopping.max_evaluations = 20000;
    const Result r = minimize(Problem::box(10, -100, 100, test::shifted_sphere(test::shift(10, 100))), options);
    INFO("seed " << seed);
    CHECK(r.evaluations <= 20000);
    CHECK(r.best_fitness < 1e-8);
    CHECK((r.best_position - test::shift(10, 100)).norm() < 1e-4);
  }
}

TEST_CASE("shifted Rosenbrock and Rastrigin improve by orders of magnitude") {
  Options options;
  options.seed = 11;
  options.stopping.max_evaluations = 20000;
  SECTION("Rosenbrock 10-D: at least three orders of magnitude below the first iteration's best") {
    const Result r = minimize(Problem::box(10, -30, 30, test::shifted_rosenbrock(test::shift(10, 30))), options);
    CHECK(r.best_fitness < 1e-3 * r.records.front().best);
    CHECK(r.best_fitness < 1e3);
  }
  SECTION("Rastrigin 10-D: a factor 20 below the first iteration's best") {
    // Rastrigin's ~10^10 local minima keep a 20,000-evaluation swarm at a few units.
    const Result r = minimize(Problem::box(10, -5.12, 5.12, test::shifted_rastrigin(test::shift(10, 5.12))), options);
    CHECK(r.best_fitness < 0.05 * r.records.front().best);
    CHECK(r.best_fitness < 10.0);
  }
}

TEST_CASE("default options find Rastrigin 10-D's global optimum within 50,000 evaluations") {
  // Comprehensive learning (the default): every seed ends more than five orders of magnitude
  // below the first iteration's ~100, in the global optimum's basin (the nearest local minimum
  // is ~1 away), and the median reaches the optimum (the constriction rule's median was 5 here).
  std::vector<double> finals;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Options options;
    options.seed = seed;
    options.stopping.max_evaluations = 50000;
    const Result r = minimize(Problem::box(10, -5.12, 5.12, test::shifted_rastrigin(test::shift(10, 5.12))), options);
    INFO("seed " << seed << ": first " << r.records.front().best << ", final " << r.best_fitness);
    CHECK(r.records.front().best > 50.0);
    CHECK(r.best_fitness < 1e-3);
    finals.push_back(r.best_fitness);
  }
  std::sort(finals.begin(), finals.end());
  CHECK(finals[4] < 1e-8);
  CHECK(finals[5] < 1e-8);
}

TEST_CASE("every velocity rule with every topology converges on the sphere") {
  const auto rule = GENERATE(VelocityRule::inertia, VelocityRule::constriction, VelocityRule::spso2011,
                             VelocityRule::comprehensive_learning);
  const auto topology = GENERATE(Topology::global_best, Topology::ring, Topology::von_neumann,
                                 Topology::adaptive_random);
  Options options;
  options.velocity = rule;
  options.inertia = InertiaSchedule::linear;  // the constant 0.9 of the inertia rule diverges
  options.topology = topology;
  options.seed = 5;
  options.stopping.max_evaluations = 40000;
  const Result r = minimize(Problem::box(10, -100, 100, test::shifted_sphere(test::shift(10, 100))), options);
  INFO(to_string(rule) << " / " << to_string(topology) << ": first " << r.records.front().best
                       << ", final " << r.best_fitness);
  CHECK(r.records.front().best > 1000.0);
  CHECK(r.best_fitness < 1e-3);
}

TEST_CASE("every inertia schedule converges on the sphere with a stable setting") {
  const auto schedule = GENERATE(InertiaSchedule::constant, InertiaSchedule::linear, InertiaSchedule::sigmoid);
  Options options;
  options.velocity = VelocityRule::inertia;
  options.inertia = schedule;
  options.topology = Topology::global_best;
  if (schedule == InertiaSchedule::constant) {
    // The constant weight equivalent to constriction (w = χ, c = χ·2.05) is stable.
    options.inertia_start = 0.7298;
    options.cognitive = options.social = 1.49618;
  }
  options.seed = 9;
  options.stopping.max_evaluations = 20000;
  const Result r = minimize(Problem::box(10, -100, 100, test::shifted_sphere(test::shift(10, 100))), options);
  INFO(to_string(schedule) << ": final " << r.best_fitness);
  CHECK(r.best_fitness < 1e-4);
}

TEST_CASE("the sigmoid inertia weight falls from inertia_start to inertia_end, halfway at n·K") {
  Options options;
  options.velocity = VelocityRule::inertia;
  options.inertia = InertiaSchedule::sigmoid;
  options.stopping.max_iterations = 400;  // K = 400, n = 0.25: halfway at k = 100
  const Result r = minimize(Problem::box(3, -1, 1, test::shifted_sphere(Eigen::VectorXd::Zero(3))), options);
  REQUIRE(r.records.size() == 400);
  CHECK(r.records[0].inertia == 0.0);  // no move in the first iteration
  // Record k + 1 used the weight of move k (moves are counted from 0).
  CHECK(r.records[1].inertia == Approx(0.9).margin(1e-6));
  CHECK(r.records[101].inertia == Approx(0.65).margin(1e-12));
  CHECK(r.records[399].inertia == Approx(0.4).margin(1e-6));
  for (std::size_t k = 2; k < r.records.size(); ++k) CHECK(r.records[k].inertia <= r.records[k - 1].inertia);
}

TEST_CASE("the linear inertia weight falls from 0.9 to 0.4 over K iterations") {
  Options options;
  options.velocity = VelocityRule::inertia;
  options.inertia = InertiaSchedule::linear;
  options.swarm_size = 10;
  options.stopping.max_evaluations = 1010;  // K = ceil(1010 / 10) = 101
  const Result r = minimize(Problem::box(2, -1, 1, test::shifted_sphere(Eigen::VectorXd::Zero(2))), options);
  REQUIRE(r.records.size() == 101);
  CHECK(r.records[1].inertia == Approx(0.9));
  CHECK(r.records[51].inertia == Approx(0.9 - 0.5 * 50.0 / 101.0));
  CHECK(r.records[100].inertia == Approx(0.9 - 0.5 * 99.0 / 101.0));
}

TEST_CASE("injected initial positions are evaluated first, so the result is never worse") {
  const Eigen::VectorXd o = test::shift(5, 10);
  Options options;
  options.initial_positions = {std::vector<double>(o.data(), o.data() + o.size())};
  options.stopping.max_iterations = 3;
  const Result r = minimize(Problem::box(5, -10, 10, test::shifted_sphere(o)), options);
  CHECK(r.records.front().best == 0.0);
  CHECK(r.best_fitness == 0.0);
}

TEST_CASE("comprehensive learning as published (no social term) converges on the sphere") {
  // Pure CLPSO (social = 0): each dimension follows one exemplar's personal best, so it is slower
  // on the sphere than with the social term, but it converges.
  Options options;
  options.velocity = VelocityRule::comprehensive_learning;
  options.social = 0.0;
  options.seed = 4;
  options.stopping.max_evaluations = 40000;
  const Result r = minimize(Problem::box(10, -100, 100, test::shifted_sphere(test::shift(10, 100))), options);
  INFO("first " << r.records.front().best << ", final " << r.best_fitness);
  CHECK(r.records.front().best > 1000.0);
  CHECK(r.best_fitness < 1e-6);
}

TEST_CASE("comprehensive learning: the inertia falls linearly 0.9 -> 0.4 over K, or is 0.7298 without K") {
  Options options;
  options.velocity = VelocityRule::comprehensive_learning;
  options.swarm_size = 10;
  options.stopping.max_evaluations = 1010;  // K = 101
  const Result r = minimize(Problem::box(2, -1, 1, test::shifted_sphere(Eigen::VectorXd::Zero(2))), options);
  REQUIRE(r.records.size() == 101);
  CHECK(r.records[0].inertia == 0.0);
  CHECK(r.records[1].inertia == Approx(0.9));
  CHECK(r.records[51].inertia == Approx(0.9 - 0.5 * 50.0 / 101.0));
  Options unbounded = options;
  unbounded.stopping = {};
  unbounded.stopping.stall_iterations = 20;  // no iteration or evaluation limit: no horizon K
  const Result u = minimize(Problem::box(2, -1, 1, test::shifted_sphere(Eigen::VectorXd::Zero(2))), unbounded);
  REQUIRE(u.records.size() >= 2);
  CHECK(u.records[1].inertia == Approx(0.7298));
}
