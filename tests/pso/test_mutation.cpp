// Mutation (turbulence) of integer dimensions, Options::mutation_probability (issue 6): off by
// default and then without effect on the stream; on, it keeps codes integral and in range,
// resumes bit for bit, and gets a converged swarm out of a deceptive integer trap.
#include <catch2/catch.hpp>

#include <cmath>

#include "functions.hpp"

using namespace psfc::pso;
using nlohmann::json;

namespace {
// The robot optimiser's integer setting (inertia, sigmoid, ring).
Options integer_options(std::uint64_t seed, double mutation,
                        MutationCentre centre = MutationCentre::position) {
  Options o;
  o.velocity = VelocityRule::inertia;
  o.inertia = InertiaSchedule::sigmoid;
  o.topology = Topology::ring;
  o.swarm_size = 20;
  o.seed = seed;
  o.stopping.max_iterations = 1000;
  o.stopping.target_fitness = 0.0;
  o.mutation_probability = mutation;
  o.mutation_centre = centre;
  return o;
}

// A deceptive trap on {-1, 0, 1}^10: every code other than −1 costs 1, so every coordinate on its
// own leads to the lower bound (the all −1 vector, fitness 1, where bound absorption also stops
// the velocity), but the optimum (fitness 0) has +1 in its last two codes: two codes away in each,
// with every vector between costing more, so no swarm that has agreed on −1 moves there.
void trap(const test::Positions& x, test::Fitness f) {
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const bool optimum = (x.row(i).head(8).array() == -1.0).all() && x(i, 8) == 1.0 && x(i, 9) == 1.0;
    f(i) = optimum ? 0.0 : 1.0 + static_cast<double>((x.row(i).array() != -1.0).count());
  }
}

}  // namespace

TEST_CASE("mutation_probability 0 (the default) leaves the run bit-identical") {
  const auto rule = GENERATE(VelocityRule::inertia, VelocityRule::comprehensive_learning);
  Problem mixed;
  mixed.variables = {{-1, 1, VariableKind::integer}, {0, 4, VariableKind::integer}, {-2, 3, VariableKind::continuous}};
  mixed.fitness = [](const test::Positions& x, test::Fitness f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) f(i) = std::abs(x(i, 0) - 1) + std::abs(x(i, 1) - 3) + x(i, 2) * x(i, 2);
  };
  Options plain;
  plain.velocity = rule;
  plain.seed = 5;
  plain.stopping.max_iterations = 60;
  Options off = plain;
  off.mutation_probability = 0.0;
  Options on = plain;
  on.mutation_probability = 0.05;
  const Result a = Swarm(mixed, plain).run(), b = Swarm(mixed, off).run(), c = Swarm(mixed, on).run();
  CHECK(Options{}.mutation_probability == 0.0);
  CHECK(test::same_result(a, b));
  // The check can fail: the same run with mutation on is another run.
  CHECK_FALSE(test::same_result(a, c));
}

TEST_CASE("with mutation, integer codes stay integral and in range, continuous ones in the box") {
  const auto bounds = GENERATE(BoundHandling::absorb, BoundHandling::reflect, BoundHandling::random);
  const double probability = GENERATE(0.05, 1.0);
  const auto centre = GENERATE(MutationCentre::position, MutationCentre::personal_best);
  Problem problem;
  problem.variables = {{-1, 1, VariableKind::integer},
                       {0, 4, VariableKind::integer},
                       {-2, 3, VariableKind::continuous},
                       {7, 7, VariableKind::integer}};  // one value: nothing to mutate to
  std::size_t violations = 0, rows = 0;
  std::array<std::size_t, 5> seen{};
  problem.fitness = [&](const test::Positions& x, test::Fitness f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      ++rows;
      const double a = x(i, 0), b = x(i, 1), c = x(i, 2);
      if (std::floor(a) != a || a < -1 || a > 1) ++violations;
      if (std::floor(b) != b || b < 0 || b > 4) ++violations;
      if (!(c >= -2 && c <= 3)) ++violations;
      if (x(i, 3) != 7.0) ++violations;
      if (b >= 0 && b <= 4) ++seen[static_cast<std::size_t>(b)];
      f(i) = std::abs(a) + std::abs(b - 2) + c * c;
    }
  };
  Options o;
  o.velocity = VelocityRule::inertia;
  o.inertia = InertiaSchedule::sigmoid;
  o.bounds = bounds;
  o.seed = 9;
  o.swarm_size = 10;
  o.stopping.max_iterations = 200;
  o.mutation_probability = probability;
  o.mutation_centre = centre;
  Swarm swarm(problem, o);
  swarm.run();
  INFO(to_string(bounds) << ", p = " << probability << ", " << to_string(centre));
  CHECK(rows == 2000);
  CHECK(violations == 0);
  // After convergence to b = 2 only mutation visits the other values: all of them, and with
  // p = 1 every coordinate changes every iteration, so b = 2 is not held.
  for (std::size_t value = 0; value < 5; ++value) CHECK(seen[value] > 0);
  if (probability == 1.0) CHECK(seen[2] < rows / 2);
}

TEST_CASE("mutation: save at iteration k and resume equals the uninterrupted run") {
  const auto centre = GENERATE(MutationCentre::position, MutationCentre::personal_best);
  const Problem p = Problem::integer(10, -1, 1, trap);
  Options o = integer_options(3, 0.05, centre);
  o.stopping.target_fitness = -1.0;  // never met: the run goes its 120 iterations
  o.stopping.max_iterations = 120;
  const Result whole = Swarm(p, o).run();
  for (std::size_t k : {1u, 2u, 57u}) {
    Swarm first(p, o);
    for (std::size_t i = 0; i < k; ++i) first.step();
    Swarm second = Swarm::from_state(p, o, json::parse(first.state_json().dump()));
    INFO(to_string(centre) << ", saved at " << k);
    CHECK(test::same_result(whole, second.run()));
  }
}

TEST_CASE("mutation gets the swarm out of a deceptive integer trap that holds the plain swarm") {
  const auto centre = GENERATE(MutationCentre::position, MutationCentre::personal_best);
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    INFO(to_string(centre) << ", seed " << seed);
    const Result plain = minimize(Problem::integer(10, -1, 1, trap), integer_options(seed, 0.0));
    const Result mutated = minimize(Problem::integer(10, -1, 1, trap), integer_options(seed, 0.05, centre));
    CHECK(plain.best_fitness == 1.0);  // stuck at the all −1 vector
    CHECK(plain.stop_reason == StopReason::max_iterations);
    CHECK(mutated.best_fitness == 0.0);
    CHECK(mutated.stop_reason == StopReason::target_fitness);
    Eigen::VectorXd optimum = Eigen::VectorXd::Constant(10, -1.0);
    optimum(8) = 1.0;
    optimum(9) = 1.0;
    CHECK(mutated.best_position == optimum);
  }
}

TEST_CASE("mutation_probability outside [0, 1] is refused") {
  const double bad = GENERATE(-0.1, 1.5, std::nan(""));
  Options o = integer_options(1, bad);
  CHECK_THROWS_WITH(Swarm(Problem::integer(3, -1, 1, trap), o), Catch::Contains("mutation_probability"));
}
