#include "rule_search.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include <psfc/pso/pso.hpp>

namespace psfc::tools {

std::uint64_t code_index(const CodeRow& codes) {
  std::uint64_t index = 0;
  for (Eigen::Index d = 0; d < codes.size(); ++d) {
    const double c = codes(d);
    if (c != -1.0 && c != 0.0 && c != 1.0)
      throw std::invalid_argument("rule search: code " + std::to_string(d) + " is " + std::to_string(c) +
                                  ", not -1, 0 or 1");
    index = index * 3 + static_cast<std::uint64_t>(c + 1.0);
  }
  return index;
}

// --- the shared memo -------------------------------------------------------------------------

CodeMemo::CodeMemo(pso::BatchFitness objective, bool enabled) : objective_(std::move(objective)), enabled_(enabled) {}

void CodeMemo::preload(std::vector<double> values) {
  if (enabled_) table_ = std::move(values);
}

void CodeMemo::operator()(const Eigen::Ref<const Eigen::MatrixXd>& codes, Eigen::Ref<Eigen::VectorXd> fitness) {
  if (!enabled_) {
    objective_(codes, fitness);
    computed_ += static_cast<std::size_t>(codes.rows());
    return;
  }
  if (!table_.empty()) {
    for (Eigen::Index r = 0; r < codes.rows(); ++r) fitness(r) = table_.at(code_index(codes.row(r)));
    looked_up_ += static_cast<std::size_t>(codes.rows());
    return;
  }
  for (Eigen::Index r = 0; r < codes.rows(); ++r) (void)code_index(codes.row(r));  // only -1, 0, 1
  if (!known_) known_.emplace(static_cast<std::size_t>(codes.cols()));
  const pso::FitnessCache::Counts counts = known_->evaluate(objective_, codes, fitness);
  computed_ += counts.evaluated;
  looked_up_ += counts.hits;
}

// --- one run's bookkeeping -------------------------------------------------------------------

namespace {

/// The distinct vectors of one run, its best and when it first reached the target. Every
/// method scores through evaluate(), so the accounting is the same for all of them.
class RunTracker {
 public:
  RunTracker(const SearchProblem& problem, std::string method, std::uint64_t seed) : problem_(problem) {
    if (problem.dimension == 0 || problem.base_codes.size() != problem.dimension)
      throw std::invalid_argument("rule search: the base codes must have `dimension` entries");
    if (problem.budget == 0) throw std::invalid_argument("rule search: the budget must be at least 1");
    record_.method = std::move(method);
    record_.seed = seed;
    record_.best_fitness = std::numeric_limits<double>::infinity();
    const double space = std::pow(3.0, static_cast<double>(problem.dimension));
    limit_ = space < static_cast<double>(problem.budget) ? static_cast<std::size_t>(space) : problem.budget;
  }

  /// Distinct evaluations still allowed (the budget, or the space when it is smaller).
  std::size_t remaining() const noexcept { return limit_ - record_.evaluations; }
  const double* known(std::uint64_t key) const {
    const auto it = seen_.find(key);
    return it == seen_.end() ? nullptr : &it->second;
  }

  /// Scores rows: vectors this run has seen are answered from its own record (not counted),
  /// new ones go to the objective in one call and count, in row order.
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& codes, Eigen::Ref<Eigen::VectorXd> fitness) {
    std::vector<Eigen::Index> fresh;
    for (Eigen::Index r = 0; r < codes.rows(); ++r) {
      if (const double* v = known(code_index(codes.row(r)))) fitness(r) = *v;
      else fresh.push_back(r);
    }
    if (fresh.empty()) return;
    Eigen::MatrixXd rows(static_cast<Eigen::Index>(fresh.size()), codes.cols());
    for (std::size_t k = 0; k < fresh.size(); ++k) rows.row(static_cast<Eigen::Index>(k)) = codes.row(fresh[k]);
    Eigen::VectorXd values(rows.rows());
    problem_.objective(rows, values);
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      const auto r = static_cast<Eigen::Index>(k);
      fitness(fresh[k]) = values(r);
      if (!seen_.emplace(code_index(rows.row(r)), values(r)).second) continue;  // twice in one batch
      ++record_.evaluations;
      if (values(r) < record_.best_fitness) {
        record_.best_fitness = values(r);
        record_.best_codes.assign(static_cast<std::size_t>(rows.cols()), 0);
        for (Eigen::Index d = 0; d < rows.cols(); ++d)
          record_.best_codes[static_cast<std::size_t>(d)] = static_cast<int>(rows(r, d));
      }
      if (problem_.target && !record_.evaluations_to_target && values(r) <= *problem_.target)
        record_.evaluations_to_target = record_.evaluations;
    }
  }

  void evaluate_base() {
    Eigen::MatrixXd base(1, static_cast<Eigen::Index>(problem_.dimension));
    for (std::size_t d = 0; d < problem_.dimension; ++d) base(0, static_cast<Eigen::Index>(d)) = problem_.base_codes[d];
    Eigen::VectorXd f(1);
    evaluate(base, f);
  }

  RunRecord& record() noexcept { return record_; }

 private:
  const SearchProblem& problem_;
  RunRecord record_;
  std::size_t limit_ = 0;
  std::unordered_map<std::uint64_t, double> seen_;
};

}  // namespace

// --- libpso ----------------------------------------------------------------------------------

RunRecord run_libpso(const std::string& method, pso::Options options, const SearchProblem& problem,
                     std::uint64_t seed) {
  RunTracker tracker(problem, method, seed);
  const std::vector<double> base(problem.base_codes.begin(), problem.base_codes.end());
  if (options.initial_positions.empty() || options.initial_positions.front() != base)
    options.initial_positions.insert(options.initial_positions.begin(), base);
  options.stopping.max_evaluations = problem.budget;
  options.cache = true;
  options.seed = seed;
  const pso::Problem integer = pso::Problem::integer(
      problem.dimension, -1, 1,
      [&tracker](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) { tracker.evaluate(x, f); });
  const pso::Result result = pso::minimize(integer, options);
  if (result.evaluations != tracker.record().evaluations)
    throw std::logic_error("rule search: libpso counted " + std::to_string(result.evaluations) +
                           " distinct evaluations, the tracker " + std::to_string(tracker.record().evaluations));
  return std::move(tracker.record());
}

// --- NLopt on the continuous relaxation ------------------------------------------------------

const std::vector<std::pair<std::string, nlopt::algorithm>>& nlopt_algorithms() {
  static const std::vector<std::pair<std::string, nlopt::algorithm>> all{{"GN_CRS2_LM", nlopt::GN_CRS2_LM},
                                                                        {"GN_ISRES", nlopt::GN_ISRES},
                                                                        {"GN_ESCH", nlopt::GN_ESCH},
                                                                        {"GN_DIRECT_L", nlopt::GN_DIRECT_L}};
  return all;
}

namespace {

struct NloptRun {
  RunTracker* tracker;
  std::size_t calls = 0, call_limit = 0;
  Eigen::MatrixXd row;      // 1 × n, the rounded codes
  Eigen::VectorXd value;    // 1
};

// Rounds to the nearest code; ±1.5 (the box's edge) belongs to ±1, so each code's basin has
// width 1 (SPEC §5's rounding integer coding).
double to_code(double x) { return x <= -0.5 ? -1.0 : x >= 0.5 ? 1.0 : 0.0; }

double nlopt_objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto* run = static_cast<NloptRun*>(data);
  if (++run->calls > run->call_limit) throw nlopt::forced_stop();
  for (unsigned d = 0; d < n; ++d) run->row(0, static_cast<Eigen::Index>(d)) = to_code(x[d]);
  if (const double* v = run->tracker->known(code_index(run->row.row(0)))) return *v;
  if (run->tracker->remaining() == 0) throw nlopt::forced_stop();
  run->tracker->evaluate(run->row, run->value);
  return run->value(0);
}

}  // namespace

RunRecord run_nlopt(nlopt::algorithm algorithm, const SearchProblem& problem, std::uint64_t seed) {
  RunTracker tracker(problem, nlopt::algorithm_name(algorithm), seed);
  for (const auto& [name, a] : nlopt_algorithms())
    if (a == algorithm) tracker.record().method = name;
  tracker.evaluate_base();
  const auto n = static_cast<unsigned>(problem.dimension);
  nlopt::srand(seed);
  nlopt::opt opt(algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, -1.5));
  opt.set_upper_bounds(std::vector<double>(n, 1.5));
  NloptRun run{&tracker, 0, problem.call_limit_factor * problem.budget, Eigen::MatrixXd(1, n), Eigen::VectorXd(1)};
  opt.set_min_objective(nlopt_objective, &run);
  opt.set_maxeval(static_cast<int>(std::min<std::size_t>(run.call_limit + 1, std::numeric_limits<int>::max())));
  std::vector<double> x(problem.base_codes.begin(), problem.base_codes.end());
  double value = 0.0;
  try {
    if (tracker.remaining() > 0) opt.optimize(x, value);
  } catch (const std::exception&) {
    // forced stop at the budget or the call limit, or a method giving up (roundoff): the
    // tracked best counts.
  }
  return std::move(tracker.record());
}

// --- uniform random search -------------------------------------------------------------------

RunRecord run_random(const SearchProblem& problem, std::uint64_t seed) {
  RunTracker tracker(problem, "random", seed);
  tracker.evaluate_base();
  pso::Random random(seed);
  const auto n = static_cast<Eigen::Index>(problem.dimension);
  constexpr Eigen::Index kBatch = 64;
  Eigen::MatrixXd batch(kBatch, n);
  Eigen::VectorXd fitness(kBatch);
  Eigen::RowVectorXd draw(n);
  std::unordered_set<std::uint64_t> in_batch;
  const std::size_t draw_limit = problem.call_limit_factor * problem.budget;
  std::size_t draws = 0;
  while (tracker.remaining() > 0 && draws < draw_limit) {
    const auto want = static_cast<Eigen::Index>(std::min<std::size_t>(kBatch, tracker.remaining()));
    Eigen::Index rows = 0;
    in_batch.clear();
    while (rows < want && draws < draw_limit) {
      for (Eigen::Index d = 0; d < n; ++d) draw(d) = static_cast<double>(random.below(3)) - 1.0;
      ++draws;
      const std::uint64_t key = code_index(draw);
      if (tracker.known(key) || !in_batch.insert(key).second) continue;
      batch.row(rows++) = draw;
    }
    if (rows == 0) break;
    tracker.evaluate(batch.topRows(rows), fitness.head(rows));
  }
  return std::move(tracker.record());
}

}  // namespace psfc::tools
