// Integer coding (SPEC §5): decoded values are exact integers in range; bounds always hold.
#include <catch2/catch.hpp>

#include <cmath>

#include "functions.hpp"

using namespace psfc::pso;

TEST_CASE("a hidden ternary target of length 20 is found exactly (fitness = Hamming distance)") {
  Eigen::VectorXd target(20);
  Random hidden(2024);
  for (Eigen::Index d = 0; d < 20; ++d) target(d) = static_cast<double>(hidden.below(3)) - 1.0;
  bool all_in_range = true;
  const auto hamming = [&](const test::Positions& x, test::Fitness f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      double wrong = 0;
      for (Eigen::Index d = 0; d < x.cols(); ++d) {
        const double c = x(i, d);
        if (!(c == -1.0 || c == 0.0 || c == 1.0)) all_in_range = false;
        wrong += c != target(d);
      }
      f(i) = wrong;
    }
  };
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    // The robot optimiser's setting: inertia rule with the sigmoid schedule (SDIW, SPEC §5).
    Options options;
    options.velocity = VelocityRule::inertia;
    options.inertia = InertiaSchedule::sigmoid;
    options.seed = seed;
    options.stopping.max_iterations = 500;
    options.stopping.target_fitness = 0.0;
    const Result r = minimize(Problem::integer(20, -1, 1, hamming), options);
    INFO("seed " << seed << ": " << r.evaluations << " evaluations");
    CHECK(r.stop_reason == StopReason::target_fitness);
    CHECK(r.best_fitness == 0.0);
    CHECK(r.best_position == target);
  }
  CHECK(all_in_range);
}

TEST_CASE("decoded integers never leave their range and continuous coordinates never leave the box") {
  const auto bounds = GENERATE(BoundHandling::absorb, BoundHandling::reflect, BoundHandling::random);
  const auto rule = GENERATE(VelocityRule::inertia, VelocityRule::constriction, VelocityRule::spso2011,
                              VelocityRule::comprehensive_learning);
  Problem problem;
  // Mixed: integer {-1, 0, 1}, integer {0..4}, continuous [-2, 3], continuous [10, 10.5].
  problem.variables = {{-1, 1, VariableKind::integer},
                       {0, 4, VariableKind::integer},
                       {-2, 3, VariableKind::continuous},
                       {10, 10.5, VariableKind::continuous}};
  std::size_t violations = 0, rows = 0;
  std::array<bool, 3> seen_code{};
  problem.fitness = [&](const test::Positions& x, test::Fitness f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      ++rows;
      const double a = x(i, 0), b = x(i, 1);
      if (std::floor(a) != a || a < -1 || a > 1) ++violations;
      if (std::floor(b) != b || b < 0 || b > 4) ++violations;
      if (!(x(i, 2) >= -2 && x(i, 2) <= 3)) ++violations;
      if (!(x(i, 3) >= 10 && x(i, 3) <= 10.5)) ++violations;
      if (a >= -1 && a <= 1 && std::floor(a) == a) seen_code[static_cast<std::size_t>(a + 1)] = true;
      // The optimum lies outside the box (corner pressure): a = 7, b = -3, c = 9, d = 0.
      f(i) = (a - 7) * (a - 7) + (b + 3) * (b + 3) + (x(i, 2) - 9) * (x(i, 2) - 9) + x(i, 3) * x(i, 3) +
             0.01 * std::sin(13 * x(i, 2));
    }
  };
  Options options;
  options.velocity = rule;
  // The inertia rule's constant 0.9 is unstable: under reflect its best then misses the bound by
  // up to 0.03 (27 of 40 seeds beyond 1e-3, measured); the linear schedule settles (40 of 40).
  options.inertia = InertiaSchedule::linear;
  options.bounds = bounds;
  options.velocity_clamp = 0.0;  // no clamp: the bound handling alone must hold the box
  options.seed = 3;
  options.stopping.max_iterations = 200;
  const Result r = minimize(problem, options);
  INFO(to_string(rule) << " / " << to_string(bounds));
  CHECK(rows > 0);
  CHECK(violations == 0);
  CHECK(seen_code[0]);
  CHECK(seen_code[2]);
  CHECK(r.best_position(0) == 1.0);
  CHECK(r.best_position(1) == 0.0);
  // Redrawn coordinates restart inside, so `random` closes in on a bound more slowly.
  CHECK(r.best_position(3) == Approx(10.0).margin(bounds == BoundHandling::random ? 0.05 : 1e-3));
}

TEST_CASE("every integer of a range has an equal basin: uniform draws decode evenly") {
  // One iteration of a large swarm is uniform in [lo − 0.5, hi + 0.5]: each code gets 1/3.
  std::array<std::size_t, 3> counts{};
  Options options;
  options.swarm_size = 30000;
  options.cache = false;  // count every particle
  options.stopping.max_iterations = 1;
  minimize(Problem::integer(1, -1, 1,
                            [&](const test::Positions& x, test::Fitness f) {
                              for (Eigen::Index i = 0; i < x.rows(); ++i) {
                                ++counts[static_cast<std::size_t>(x(i, 0) + 1)];
                                f(i) = 0;
                              }
                            }),
           options);
  for (const auto c : counts) CHECK(std::abs(static_cast<double>(c) - 10000.0) < 400.0);  // > 4 sigma
}

TEST_CASE("bad problems and options are rejected with the offending field named") {
  const auto f = [](const test::Positions&, test::Fitness) {};
  CHECK_THROWS_WITH(Swarm(Problem::box(0, 0, 1, f), Options{}), Catch::Contains("dimension 0"));
  CHECK_THROWS_WITH(Swarm(Problem::box(2, 1, 1, f), Options{}), Catch::Contains("variable 0"));
  Problem p = Problem::integer(2, -1, 1, f);
  p.variables[1].upper = 1.5;
  CHECK_THROWS_WITH(Swarm(p, Options{}), Catch::Contains("variable 1") && Catch::Contains("integral"));
  Options o;
  o.initial_positions = {{0.0, 2.0}};
  CHECK_THROWS_WITH(Swarm(Problem::integer(2, -1, 1, f), o), Catch::Contains("initial_positions[0][1]"));
  o.initial_positions = {{0.0}};
  CHECK_THROWS_WITH(Swarm(Problem::integer(2, -1, 1, f), o), Catch::Contains("initial_positions[0]"));
  Options sigmoid;
  sigmoid.velocity = VelocityRule::inertia;
  sigmoid.inertia = InertiaSchedule::sigmoid;
  CHECK_THROWS_WITH(Swarm(Problem::box(2, 0, 1, f), sigmoid), Catch::Contains("max_iterations"));
}
