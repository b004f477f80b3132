// Comprehensive learning (CLPSO, Liang et al. 2006): the exemplars each particle's dimensions
// learn from, seen through the saved state after the first move (which draws them).
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

#include "functions.hpp"

using namespace psfc::pso;
using nlohmann::json;

namespace {
constexpr std::size_t kSize = 40, kDim = 30;

// The state after the first move (which draws the exemplars); `before` receives the state just
// before it, whose personal bests the tournaments compared.
json state_after_first_move(double pc_min, double pc_max, std::uint64_t seed, json* before = nullptr) {
  Options o;
  o.velocity = VelocityRule::comprehensive_learning;
  o.swarm_size = kSize;
  o.learning_probability_min = pc_min;
  o.learning_probability_max = pc_max;
  o.seed = seed;
  o.stopping.max_iterations = 10;
  Swarm s(Problem::box(kDim, -5.12, 5.12, test::shifted_rastrigin(test::shift(kDim, 5.12))), o);
  s.step();
  if (before) *before = s.state_json();
  s.step();  // the first move draws every particle's exemplars
  return s.state_json();
}
}  // namespace

TEST_CASE("learning probability 0: each particle learns exactly one dimension from another") {
  const json s = state_after_first_move(0.0, 0.0, 1);
  REQUIRE(s["exemplars"].size() == kSize);
  for (std::size_t i = 0; i < kSize; ++i) {
    const auto& row = s["exemplars"][i];
    REQUIRE(row.size() == kDim);
    std::size_t others = 0;
    for (const auto& e : row) others += e.get<std::size_t>() != i;
    INFO("particle " << i);
    CHECK(others == 1);
  }
}

TEST_CASE("learning probability 1: every dimension learns from another particle, won by tournament") {
  json before;
  const json s = state_after_first_move(1.0, 1.0, 2, &before);
  std::vector<double> fitness;
  for (const auto& f : before["personal_best_fitness"]) fitness.push_back(f.get<double>());
  // Rank of each particle's personal best, 0 = best, 1 = worst.
  std::vector<std::size_t> order(kSize);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] < fitness[b]; });
  std::vector<double> rank(kSize);
  for (std::size_t r = 0; r < kSize; ++r) rank[order[r]] = static_cast<double>(r) / (kSize - 1);
  double rank_sum = 0.0;
  for (std::size_t i = 0; i < kSize; ++i)
    for (const auto& e : s["exemplars"][i]) {
      const auto j = e.get<std::size_t>();
      CHECK(j != i);
      CHECK(j < kSize);
      rank_sum += rank[j];
    }
  // Uniform picks would average rank 0.5; the better of two averages 1/3 (1,200 picks: the
  // standard error is about 0.007).
  const double mean_rank = rank_sum / (kSize * kDim);
  INFO("mean exemplar rank " << mean_rank);
  CHECK(mean_rank < 0.38);
  CHECK(mean_rank > 0.29);
}

TEST_CASE("exemplars are re-drawn only after refresh_gap iterations without a better personal best") {
  // A flat fitness: no personal best ever improves after the first iteration, so with m = 3 the
  // exemplars drawn in the first move (iteration 2) stay through iterations 3 and 4 and are
  // replaced in iteration 5, when the stall counter has reached 3.
  Options o;
  o.velocity = VelocityRule::comprehensive_learning;
  o.refresh_gap = 3;
  o.learning_probability_min = o.learning_probability_max = 0.5;
  o.stopping.max_iterations = 20;
  Swarm s(Problem::box(kDim, -1, 1, [](const test::Positions&, test::Fitness f) { f.setConstant(1.0); }), o);
  std::vector<json> exemplars, stall;
  for (int k = 0; k < 6; ++k) {
    s.step();
    if (k >= 1) {
      const json j = s.state_json();
      exemplars.push_back(j["exemplars"]);
      stall.push_back(j["learning_stall"]);
    }
  }
  // exemplars[0] after iteration 2, ..., exemplars[4] after iteration 6.
  CHECK(exemplars[0] == exemplars[1]);
  CHECK(exemplars[1] == exemplars[2]);
  CHECK(exemplars[2] != exemplars[3]);
  CHECK(exemplars[3] == exemplars[4]);
  CHECK(stall[0][0] == 1);  // reset at the draw of iteration 2, then one iteration without gain
  CHECK(stall[2][0] == 3);
  CHECK(stall[3][0] == 1);
}

TEST_CASE("bad comprehensive learning options are rejected with the field named") {
  const auto f = [](const test::Positions&, test::Fitness g) { g.setZero(); };
  Options o;
  o.velocity = VelocityRule::comprehensive_learning;
  o.refresh_gap = 0;
  CHECK_THROWS_WITH(Swarm(Problem::box(2, 0, 1, f), o), Catch::Contains("refresh_gap"));
  o.refresh_gap = 7;
  o.learning_probability_max = 1.5;
  CHECK_THROWS_WITH(Swarm(Problem::box(2, 0, 1, f), o), Catch::Contains("learning_probability"));
}
