// The rule-search methods on synthetic integer objectives: codes handed to the objective are
// always -1/0/1, no run exceeds its budget of distinct evaluations, the shared memo's
// accounting, and the success / evaluations-to-optimum bookkeeping against a known optimum.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <psfc/pso/pso.hpp>

#include "rule_search.hpp"

namespace tools = psfc::tools;
namespace pso = psfc::pso;

namespace {

// Records every row the objective is handed, in order, and scores it as the squared distance
// to `optimum` plus a small rugged term (so the methods have something to search).
struct Recorder {
  explicit Recorder(std::vector<int> best) : optimum(std::move(best)) {}
  std::vector<int> optimum;
  std::vector<std::vector<int>> rows;  // every row received, in order
  bool bad_code = false;               // a code outside {-1, 0, 1} was seen
  std::size_t calls = 0;

  double score(const std::vector<int>& c) const {
    double f = 0.0;
    for (std::size_t d = 0; d < c.size(); ++d) {
      const double e = c[d] - optimum[d];
      f += e * e + 0.25 * ((c[d] + static_cast<int>(d)) % 2 != 0);
    }
    return f;
  }
  pso::BatchFitness fitness() {
    return [this](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
      ++calls;
      for (Eigen::Index r = 0; r < x.rows(); ++r) {
        std::vector<int> c(static_cast<std::size_t>(x.cols()));
        for (Eigen::Index d = 0; d < x.cols(); ++d) {
          const double v = x(r, d);
          if (v != -1.0 && v != 0.0 && v != 1.0) bad_code = true;
          c[static_cast<std::size_t>(d)] = static_cast<int>(std::lround(v));
        }
        rows.push_back(c);
        f(r) = score(c);
      }
    };
  }
  std::size_t distinct() const { return std::set<std::vector<int>>(rows.begin(), rows.end()).size(); }
};

tools::SearchProblem problem_of(Recorder& rec, std::size_t budget, std::vector<int> base) {
  tools::SearchProblem p;
  p.dimension = base.size();
  p.base_codes = std::move(base);
  p.budget = budget;
  p.objective = rec.fitness();
  return p;
}

pso::Options small_swarm() {
  pso::Options o;
  o.swarm_size = 12;
  o.velocity = pso::VelocityRule::inertia;
  o.inertia = pso::InertiaSchedule::sigmoid;
  o.topology = pso::Topology::ring;
  o.stopping.max_iterations = 400;
  return o;
}

}  // namespace

TEST_CASE("rule search: code_index is pso::point_index on Problem::integer(n, -1, 1)") {
  const auto zero = [](const Eigen::Ref<const Eigen::MatrixXd>&, Eigen::Ref<Eigen::VectorXd> f) { f.setZero(); };
  const pso::Problem p = pso::Problem::integer(4, -1, 1, zero);
  for (std::size_t k = 0; k < 81; ++k) {
    const Eigen::RowVectorXd point = pso::point_at(p, k).transpose();
    CHECK(tools::code_index(point) == k);
  }
  Eigen::RowVectorXd bad(2);
  bad << 0.0, 2.0;
  CHECK_THROWS_AS(tools::code_index(bad), std::invalid_argument);
}

TEST_CASE("rule search: every NLopt algorithm gets codes in {-1, 0, 1}, the base first, within the budget") {
  for (const auto& [name, algorithm] : tools::nlopt_algorithms()) {
    INFO(name);
    Recorder rec{{1, -1, 0, 1, 1, -1, 0, 1}};  // 3^8 = 6,561 vectors, budget 300
    const std::vector<int> base{-1, -1, -1, 0, 0, 0, 1, 1};
    tools::SearchProblem p = problem_of(rec, 300, base);
    const tools::RunRecord r = tools::run_nlopt(algorithm, p, 5);
    CHECK(r.method == name);
    CHECK_FALSE(rec.bad_code);
    REQUIRE_FALSE(rec.rows.empty());
    CHECK(rec.rows.front() == base);
    CHECK(rec.distinct() == rec.rows.size());  // the objective never sees a vector twice
    CHECK(r.evaluations == rec.rows.size());
    CHECK(r.evaluations <= 300);
    CHECK(r.evaluations >= 30);  // it really searched
    CHECK(r.best_fitness <= rec.score(base));
    CHECK(rec.score(r.best_codes) == r.best_fitness);
  }
}

TEST_CASE("rule search: GN_DIRECT_L is deterministic, the stochastic ones depend on the seed") {
  Recorder a{{1, 0, -1, 1, 0, -1}}, b{{1, 0, -1, 1, 0, -1}};
  const std::vector<int> base(6, 0);
  tools::SearchProblem pa = problem_of(a, 150, base), pb = problem_of(b, 150, base);
  (void)tools::run_nlopt(nlopt::GN_DIRECT_L, pa, 1);
  (void)tools::run_nlopt(nlopt::GN_DIRECT_L, pb, 2);
  CHECK(a.rows == b.rows);
  Recorder c{{1, 0, -1, 1, 0, -1}}, d{{1, 0, -1, 1, 0, -1}};
  tools::SearchProblem pc = problem_of(c, 150, base), pd = problem_of(d, 150, base);
  (void)tools::run_nlopt(nlopt::GN_ISRES, pc, 1);
  (void)tools::run_nlopt(nlopt::GN_ISRES, pd, 2);
  CHECK(c.rows != d.rows);
}

TEST_CASE("rule search: a space smaller than the budget ends at the space, NLopt by its call limit") {
  Recorder rec{{1, -1}};  // 9 vectors, budget 50: every method ends with all 9 seen
  tools::SearchProblem p = problem_of(rec, 50, {0, 0});
  p.call_limit_factor = 20;
  const tools::RunRecord n = tools::run_nlopt(nlopt::GN_CRS2_LM, p, 3);
  CHECK(n.evaluations <= 9);
  CHECK(rec.distinct() == rec.rows.size());
  Recorder rr{{1, -1}};
  tools::SearchProblem q = problem_of(rr, 50, {0, 0});
  const tools::RunRecord r = tools::run_random(q, 3);
  CHECK(r.evaluations == 9);
  CHECK(r.best_codes == std::vector<int>{1, -1});
  CHECK(rr.distinct() == 9);
  CHECK(rr.rows.size() == 9);
}

TEST_CASE("rule search: random search and libpso stay within the budget and start at the base") {
  const std::vector<int> base{0, 1, 0, -1, 0, 1, 0};
  for (std::size_t budget : {1u, 7u, 100u, 333u}) {
    INFO("budget " << budget);
    Recorder rec{{1, 1, 1, 1, -1, -1, -1}};
    tools::SearchProblem p = problem_of(rec, budget, base);
    const tools::RunRecord r = tools::run_random(p, 9);
    CHECK(r.evaluations == budget);  // 3^7 = 2,187 > budget: random always uses all of it
    CHECK(rec.rows.size() == budget);
    CHECK(rec.distinct() == budget);
    CHECK(rec.rows.front() == base);
    CHECK_FALSE(rec.bad_code);

    Recorder swarm{{1, 1, 1, 1, -1, -1, -1}};
    tools::SearchProblem q = problem_of(swarm, budget, base);
    const tools::RunRecord s = tools::run_libpso("pso", small_swarm(), q, 9);
    CHECK(s.evaluations <= budget);
    CHECK(swarm.rows.size() == s.evaluations);
    CHECK(swarm.distinct() == s.evaluations);
    CHECK(swarm.rows.front() == base);  // the base became particle 0
    CHECK_FALSE(swarm.bad_code);
  }
}

TEST_CASE("rule search: the shared memo answers repeats across runs, each run still counts its own") {
  Recorder rec{{1, 0, 1, 0, -1, 0}};
  tools::CodeMemo memo(rec.fitness(), true);
  tools::SearchProblem p;
  p.dimension = 6;
  p.base_codes = std::vector<int>(6, 0);
  p.budget = 120;
  p.objective = std::ref(memo);
  const tools::RunRecord first = tools::run_random(p, 4);
  const std::size_t scored = rec.rows.size();
  CHECK(scored == 120);
  CHECK(memo.computed() == 120);
  const tools::RunRecord again = tools::run_random(p, 4);  // the same run: all lookups
  CHECK(rec.rows.size() == scored);
  CHECK(memo.looked_up() == 120);
  CHECK(again.evaluations == first.evaluations);
  CHECK(again.best_fitness == first.best_fitness);
  CHECK(again.best_codes == first.best_codes);
  const tools::RunRecord other = tools::run_random(p, 5);  // another seed: overlap is free
  CHECK(other.evaluations == 120);
  CHECK(memo.computed() == rec.rows.size());
  CHECK(memo.computed() < 240);  // 729 vectors, 2 × 120 draws: some shared (the base at least)
  CHECK(memo.computed() + memo.looked_up() == 360);

  // Off (sonar noise): every row reaches the objective, the runs' own accounting unchanged.
  Recorder raw{{1, 0, 1, 0, -1, 0}};
  tools::CodeMemo off(raw.fitness(), false);
  p.objective = std::ref(off);
  CHECK(tools::run_random(p, 4).evaluations == 120);
  CHECK(tools::run_random(p, 4).evaluations == 120);
  CHECK(raw.rows.size() == 240);
  CHECK(off.looked_up() == 0);
}

TEST_CASE("rule search: a preloaded enumeration answers everything without the objective") {
  Recorder truth{{-1, 1, 0, 1, -1}};
  const auto ex = pso::exhaustive_minimize(pso::Problem::integer(5, -1, 1, truth.fitness()), {256, 1000, true, {}});
  Recorder rec{{-1, 1, 0, 1, -1}};
  tools::CodeMemo memo(rec.fitness(), true);
  memo.preload(ex.values);
  tools::SearchProblem p;
  p.dimension = 5;
  p.base_codes = std::vector<int>(5, 1);
  p.budget = 60;
  p.target = ex.best_fitness;
  p.objective = std::ref(memo);
  const tools::RunRecord r = tools::run_libpso("pso", small_swarm(), p, 2);
  CHECK(rec.rows.empty());
  CHECK(memo.computed() == 0);
  CHECK(memo.looked_up() == r.evaluations);
  CHECK(truth.score(r.best_codes) == r.best_fitness);
}

TEST_CASE("rule search: success and evaluations-to-optimum match the order the objective saw") {
  const std::vector<int> optimum{1, -1, 1, 0};
  Recorder probe{optimum};
  const auto ex = pso::exhaustive_minimize(pso::Problem::integer(4, -1, 1, probe.fitness()));
  REQUIRE(ex.best_count == 1);

  for (int method = 0; method < 3; ++method) {
    INFO("method " << method);
    Recorder rec{optimum};
    tools::SearchProblem p = problem_of(rec, 81, {0, 0, 0, 0});  // budget = the whole space
    p.target = ex.best_fitness;
    const tools::RunRecord r = method == 0   ? tools::run_random(p, 11)
                               : method == 1 ? tools::run_libpso("pso", small_swarm(), p, 11)
                                             : tools::run_nlopt(nlopt::GN_CRS2_LM, p, 11);
    std::size_t position = 0;
    while (position < rec.rows.size() && rec.rows[position] != optimum) ++position;
    if (position < rec.rows.size()) {
      REQUIRE(r.evaluations_to_target.has_value());
      CHECK(*r.evaluations_to_target == position + 1);
      CHECK(r.best_fitness == ex.best_fitness);
      CHECK(r.best_codes == optimum);
    } else {
      CHECK_FALSE(r.evaluations_to_target.has_value());
    }
    if (method == 0) CHECK(position < rec.rows.size());  // random with the whole space finds it
  }
  // A target nobody reaches is never reported as reached.
  Recorder rec{optimum};
  tools::SearchProblem p = problem_of(rec, 81, {0, 0, 0, 0});
  p.target = ex.best_fitness - 1.0;
  CHECK_FALSE(tools::run_random(p, 1).evaluations_to_target.has_value());
}
