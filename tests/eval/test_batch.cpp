// The batch evaluator (SPEC §5, §6): libpso's batch signature, determinism across threads.
#include <catch2/catch.hpp>

#include <functional>
#include <memory>
#include <type_traits>

#include "psfc/cdb/rule_codes.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/noise.hpp"
#include "rollout_helpers.hpp"

using namespace psfc::eval;
namespace cdb = psfc::cdb;

namespace {

// Random decoded particles for a bbc: codes -1/0/1 as doubles, from a counter-based stream.
Eigen::MatrixXd random_particles(int bbc, int rows, std::uint64_t seed) {
  Eigen::MatrixXd m(rows, cdb::particle_length(bbc));
  std::uint64_t k = 0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < m.cols(); ++c) m(r, c) = static_cast<double>(splitmix64(seed + k++) % 3) - 1.0;
  }
  return m;
}

std::vector<std::shared_ptr<const World>> some_worlds() {
  const auto all = test::shipped_worlds();
  return {all[1], all[3], all[5], all[8], all[10]};  // field02, 04, 06, 09, 11
}

// libpso's psfc::pso::BatchFitness, spelled out here (the evaluator knows libpso only by it).
using BatchFitness = std::function<void(const Eigen::Ref<const Eigen::MatrixXd>&, Eigen::Ref<Eigen::VectorXd>)>;
static_assert(std::is_convertible_v<std::reference_wrapper<const BatchEvaluator>, BatchFitness>);
static_assert(std::is_convertible_v<BatchEvaluator, BatchFitness>);

}  // namespace

TEST_CASE("batch: through a std::function of libpso's signature, on a block of a larger matrix", "[batch]") {
  const auto worlds = some_worlds();
  const BatchEvaluator eval(worlds, cdb::sfcr(), 1, {});
  const BatchFitness f = std::cref(eval);
  const Eigen::MatrixXd big = random_particles(1, 6, 21);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(8);
  f(big.topRows(3), out.segment(2, 3));  // Ref to blocks: strided rows, offset output
  Eigen::VectorXd direct(3);
  eval(Eigen::MatrixXd(big.topRows(3)), direct);
  CHECK(out[0] == 0.0);
  CHECK(out[5] == 0.0);
  for (int p = 0; p < 3; ++p) CHECK(out[2 + p] == direct[p]);
}

TEST_CASE("batch: bit-identical fitness for 1 and 2 threads, and equal to each particle alone", "[batch]") {
  const auto worlds = some_worlds();
  const Weights weights{1.0, 1.0, 0.5, 2.0};
  for (const int bbc : {3, 7}) {
    const Eigen::MatrixXd particles = random_particles(bbc, 12, 100 + static_cast<std::uint64_t>(bbc));
    BatchOptions one;
    one.threads = 1;
    BatchOptions two;
    two.threads = 2;
    const BatchEvaluator e1(worlds, cdb::sfcr(), bbc, weights, one);
    const BatchEvaluator e2(worlds, cdb::sfcr(), bbc, weights, two);
    Eigen::VectorXd f1(particles.rows()), f2(particles.rows());
    e1(particles, f1);
    e2(particles, f2);
    for (Eigen::Index p = 0; p < particles.rows(); ++p) {
      CHECK(f1[p] == f2[p]);
      Eigen::VectorXd alone(1);
      e2(particles.row(p), alone);
      CHECK(alone[0] == f1[p]);
    }
    // Not all equal: different particles do differ (the test could not pass by accident).
    CHECK(f1.maxCoeff() > f1.minCoeff());
  }
}

TEST_CASE("batch: the sum over fields, in field order, of each field's rollout fitness", "[batch]") {
  const auto worlds = some_worlds();
  const Weights weights{1.0, 2.0, 1.0, 1.0};
  const int bbc = 5;
  const BatchEvaluator eval(worlds, cdb::sfcr(), bbc, weights);
  const Eigen::MatrixXd particles = random_particles(bbc, 4, 9);
  Eigen::MatrixXd per_field(4, static_cast<Eigen::Index>(worlds.size()));
  eval.evaluate_fields(particles, per_field);
  Eigen::VectorXd f(4);
  eval(particles, f);
  for (Eigen::Index p = 0; p < 4; ++p) {
    const cdb::Controller controller(eval.table_for(particles.row(p).transpose()));
    double sum = 0.0;
    for (std::size_t w = 0; w < worlds.size(); ++w) {
      const double direct = fitness(rollout(*worlds[w], controller), weights).total;
      CHECK(per_field(p, static_cast<Eigen::Index>(w)) == direct);
      sum += direct;
    }
    CHECK(f[p] == sum);
  }
}

TEST_CASE("batch: table_for replaces exactly the bbc's rules", "[batch]") {
  const BatchEvaluator eval(some_worlds(), cdb::sfcr(), 3, {});
  Eigen::VectorXd full(15);
  full << 0, 1, 0, 0, 0, 0, 0, 1, -1, 0, -1, -1, -1, 0, 0;  // lwall, rwall, goal
  const cdb::RuleTable t = eval.table_for(full);
  const cdb::RuleTable base = cdb::sfcr();
  for (int b = 0; b < 8; ++b) {
    if (b != 3) CHECK(t.bbcs[static_cast<std::size_t>(b)] == base.bbcs[static_cast<std::size_t>(b)]);
  }
  CHECK(t.bbcs[3].codes[1] == cdb::RuleCode{0, 1, 0, 0, 0});
  CHECK(t.bbcs[3].codes[2] == cdb::RuleCode{0, 0, 1, -1, 0});
  CHECK(t.bbcs[3].codes[3] == cdb::RuleCode{-1, -1, -1, 0, 0});
  Eigen::VectorXd wrong(10);
  wrong.setZero();
  CHECK_THROWS_AS(eval.table_for(wrong), std::invalid_argument);
  full[0] = 2.0;
  CHECK_THROWS_AS(eval.table_for(full), std::invalid_argument);
}

TEST_CASE("batch: bad construction is rejected", "[batch]") {
  CHECK_THROWS_AS(BatchEvaluator(some_worlds(), cdb::sfcr(), 8, {}), std::invalid_argument);
  CHECK_THROWS_AS(BatchEvaluator({}, cdb::sfcr(), 1, {}), std::invalid_argument);
}

TEST_CASE("batch: noise is keyed by work item: same bits for 1 and 2 threads", "[batch][noise]") {
  const auto worlds = some_worlds();
  BatchOptions one;
  one.threads = 1;
  one.rollout.noise.std_m = 0.03;
  one.rollout.noise.seed = 11;
  BatchOptions two = one;
  two.threads = 2;
  const Eigen::MatrixXd particles = random_particles(7, 6, 3);
  Eigen::VectorXd f1(6), f2(6), exact(6);
  BatchEvaluator(worlds, cdb::sfcr(), 7, {}, one)(particles, f1);
  BatchEvaluator(worlds, cdb::sfcr(), 7, {}, two)(particles, f2);
  BatchEvaluator(worlds, cdb::sfcr(), 7, {})(particles, exact);
  for (Eigen::Index p = 0; p < 6; ++p) CHECK(f1[p] == f2[p]);
  CHECK(f1 != exact);
}

TEST_CASE("evaluate_table: per-field scores equal single rollouts", "[batch]") {
  const auto worlds = some_worlds();
  const cdb::Controller sfcr(cdb::sfcr());
  BatchOptions two;
  two.threads = 2;
  const auto scores = evaluate_table(worlds, sfcr, {}, two);
  REQUIRE(scores.size() == worlds.size());
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    const RolloutOutcome out = rollout(*worlds[w], sfcr);
    CHECK(scores[w].field == worlds[w]->field.name);
    CHECK(scores[w].terms.total == fitness(out, {}).total);
    CHECK(scores[w].outcome.steps == out.steps);
    CHECK(scores[w].reached_all == out.targets[0].reached);
  }
}

TEST_CASE("batch: rows that carry behaviour parameters drive their own, repaired behaviours", "[batch][behaviours]") {
  const auto worlds = some_worlds();
  BatchOptions options;
  options.threads = 2;
  options.behaviour_coding = cdb::BehaviourCoding::select({"goal"});
  const BatchEvaluator eval(worlds, cdb::sfcr(), 7, {}, options);
  const BatchEvaluator rules_only(worlds, cdb::sfcr(), 7, {});
  REQUIRE(eval.dimension() == static_cast<std::size_t>(cdb::particle_length(7)) + 12);

  const Eigen::MatrixXd codes = random_particles(7, 3, 77);
  Eigen::MatrixXd rows(3, static_cast<Eigen::Index>(eval.dimension()));
  const std::vector<double> defaults = options.behaviour_coding.encode(cdb::BehaviourParams{});
  for (Eigen::Index r = 0; r < 3; ++r) {
    rows.row(r).head(codes.cols()) = codes.row(r);
    for (std::size_t k = 0; k < defaults.size(); ++k) rows(r, codes.cols() + static_cast<Eigen::Index>(k)) = defaults[k];
  }
  rows(1, codes.cols() + 0) = 2.5;   // goal.near_full_m above near_zero_m: repaired by sorting
  rows(2, codes.cols() + 6) = 0.5;   // goal.v_near_ahead_mps
  Eigen::VectorXd tuned(3), plain(3);
  eval(rows, tuned);
  rules_only(codes, plain);
  CHECK(tuned(0) == plain(0));  // the default behaviours: the same bits as a row without them
  for (Eigen::Index r = 1; r < 3; ++r) {
    // Independently: the same codes and behaviours as a table, through evaluate_table.
    cdb::RuleTable table = rules_only.table_for(codes.row(r).transpose());
    std::vector<double> goal = defaults;
    for (std::size_t k = 0; k < goal.size(); ++k) goal[k] = rows(r, codes.cols() + static_cast<Eigen::Index>(k));
    table.behaviours = options.behaviour_coding.decode(cdb::BehaviourParams{}, goal);
    CHECK(eval.table_for(rows.row(r).transpose()).behaviours == table.behaviours);
    double sum = 0.0;
    for (const FieldScore& s : evaluate_table(worlds, cdb::Controller(table), {})) sum += s.terms.total;
    CHECK(tuned(r) == sum);
    CHECK(tuned(r) != plain(r));
  }
  CHECK_THROWS_WITH(eval(codes, tuned), Catch::Contains("12 behaviour parameters"));
}

namespace {

// A distributor that rolls out the pairs in reversed order, split in two "ranks" (odd and even
// pairs), as psfc::mpi does on several processes: the values must be those of the local loop.
struct SplitDistributor final : PairDistributor {
  int calls = 0;
  void evaluate(const BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
                std::span<double> values, std::span<int> missed) override {
    ++calls;
    for (std::uint32_t parity = 0; parity < 2; ++parity) {
      std::vector<std::uint32_t> pairs;
      for (std::size_t k = values.size(); k-- > 0;) {
        if (k % 2 == parity) pairs.push_back(static_cast<std::uint32_t>(k));
      }
      std::vector<double> v(pairs.size());
      std::vector<int> m(missed.empty() ? 0 : pairs.size());
      evaluator.evaluate_pairs(positions, pairs, v, m);
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        values[pairs[i]] = v[i];
        if (!missed.empty()) missed[pairs[i]] = m[i];
      }
    }
  }
};

}  // namespace

TEST_CASE("batch: a distributor's pairs, in any order and split, give the local loop's bits", "[batch]") {
  const auto worlds = some_worlds();
  BatchOptions noisy;
  noisy.rollout.noise.std_m = 0.05;  // noise keyed by (field, row): a pair moved elsewhere keeps its draws
  noisy.rollout.noise.seed = 9;
  const Eigen::MatrixXd particles = random_particles(7, 5, 77);
  const BatchEvaluator local(worlds, cdb::sfcr(), 7, {}, noisy);
  BatchEvaluator spread(worlds, cdb::sfcr(), 7, {}, noisy);
  auto distributor = std::make_shared<SplitDistributor>();
  spread.set_distributor(distributor);
  const auto rows = particles.rows();
  const auto fields = static_cast<Eigen::Index>(worlds.size());
  Eigen::MatrixXd a(rows, fields), b(rows, fields), ua(rows, fields), ub(rows, fields);
  local.evaluate_fields(particles, a, ua);
  spread.evaluate_fields(particles, b, ub);
  CHECK(distributor->calls == 1);
  for (Eigen::Index p = 0; p < rows; ++p) {
    for (Eigen::Index f = 0; f < fields; ++f) {
      CHECK(a(p, f) == b(p, f));
      CHECK(ua(p, f) == ub(p, f));
    }
  }
  std::vector<double> one(1);
  const std::uint32_t outside = static_cast<std::uint32_t>(rows * fields);
  CHECK_THROWS_AS(local.evaluate_pairs(particles, std::span<const std::uint32_t>(&outside, 1), one, {}),
                  std::invalid_argument);
}
