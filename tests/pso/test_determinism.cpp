// One seed fixes the run: same seed same bits, any thread count of the batch function.
#include <catch2/catch.hpp>

#include <omp.h>

#include "functions.hpp"

using namespace psfc::pso;

namespace {
// Rastrigin evaluated row-parallel with OpenMP on `threads` threads.
BatchFitness parallel_rastrigin(int threads, std::vector<int>* thread_ids = nullptr) {
  const Eigen::VectorXd o = test::shift(8, 5.12);
  return [o, threads, thread_ids](const test::Positions& x, test::Fitness f) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      double s = 80.0;
      for (Eigen::Index d = 0; d < x.cols(); ++d) {
        const double z = x(i, d) - o(d);
        s += z * z - 10.0 * std::cos(2.0 * std::numbers::pi * z);
      }
      f(i) = s;
      if (thread_ids) {
#pragma omp critical
        thread_ids->push_back(omp_get_thread_num());
      }
    }
  };
}

Options options_for(VelocityRule rule, Topology topology, std::uint64_t seed) {
  Options o;
  o.velocity = rule;
  o.topology = topology;
  o.inertia = InertiaSchedule::sigmoid;
  o.seed = seed;
  o.stopping.max_iterations = 150;
  return o;
}
}  // namespace

TEST_CASE("the same seed gives the same bits, another seed another run") {
  const auto rule = GENERATE(VelocityRule::inertia, VelocityRule::constriction, VelocityRule::spso2011,
                              VelocityRule::comprehensive_learning);
  const Problem p = Problem::box(8, -5.12, 5.12, parallel_rastrigin(1));
  const Result a = minimize(p, options_for(rule, Topology::adaptive_random, 42));
  const Result b = minimize(p, options_for(rule, Topology::adaptive_random, 42));
  const Result c = minimize(p, options_for(rule, Topology::adaptive_random, 43));
  CHECK(test::same_result(a, b));
  CHECK_FALSE(test::same_bits(a.best_position, c.best_position));
}

TEST_CASE("1 and 2 OpenMP threads in the batch function give bit-identical runs") {
  const auto rule = GENERATE(VelocityRule::inertia, VelocityRule::constriction, VelocityRule::spso2011,
                              VelocityRule::comprehensive_learning);
  const auto topology = GENERATE(Topology::global_best, Topology::ring, Topology::von_neumann,
                                 Topology::adaptive_random);
  std::vector<int> ids;
  const Result one = minimize(Problem::box(8, -5.12, 5.12, parallel_rastrigin(1)), options_for(rule, topology, 7));
  const Result two = minimize(Problem::box(8, -5.12, 5.12, parallel_rastrigin(2, &ids)), options_for(rule, topology, 7));
  INFO(to_string(rule) << " / " << to_string(topology));
  CHECK(test::same_result(one, two));
  // Both threads really ran: static scheduling gives the second thread the second half of the rows.
  const bool second_thread_ran = std::find(ids.begin(), ids.end(), 1) != ids.end();
  CHECK(second_thread_ran);
}

TEST_CASE("an integer run with the cache is deterministic across thread counts") {
  const auto ternary = [](int threads) {
    return [threads](const test::Positions& x, test::Fitness f) {
#pragma omp parallel for num_threads(threads)
      for (Eigen::Index i = 0; i < x.rows(); ++i) {
        double s = 0;
        for (Eigen::Index d = 0; d < x.cols(); ++d) s += std::abs(x(i, d) - ((d * 7) % 3 - 1.0)) * (1.0 + 0.1 * d);
        f(i) = s;
      }
    };
  };
  Options o;
  o.seed = 99;
  o.stopping.max_iterations = 80;
  const Result one = minimize(Problem::integer(15, -1, 1, ternary(1)), o);
  const Result two = minimize(Problem::integer(15, -1, 1, ternary(2)), o);
  CHECK(test::same_result(one, two));
}
