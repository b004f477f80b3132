#include "psfc_baseline_behaviours.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#if PSFC_HAVE_PAGMO
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/rng.hpp>
#include <pagmo/utils/generic.hpp>
#endif

#include "psfc/pso/options_json.hpp"
#include "psfc/pso/pso.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/field_source.hpp"
#include "psfc/run/stage_objective.hpp"
#include "psfc_baseline_functions.hpp"
#include "statistics.hpp"

namespace psfc::baseline {
namespace {

namespace run = psfc::run;
namespace pso = psfc::pso;

struct Tracker {
  const pso::BatchFitness* objective;
  std::size_t evaluations = 0, budget = 0;
  double best = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd row;
  Eigen::VectorXd value = Eigen::VectorXd(1);
};

double nlopt_objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto* t = static_cast<Tracker*>(data);
  for (unsigned d = 0; d < n; ++d) t->row(0, d) = x[d];
  (*t->objective)(t->row, t->value);
  const double v = t->value(0);
  if (t->evaluations < t->budget) t->best = std::min(t->best, v);  // the best within the budget
  if (++t->evaluations >= t->budget) throw nlopt::forced_stop();
  return v;
}

struct RunResult {
  double best = 0.0;
  std::size_t evaluations = 0;
};

RunResult run_nlopt(nlopt::algorithm algorithm, const pso::Problem& problem, const std::vector<double>& start,
                    std::size_t budget, std::uint64_t seed) {
  const auto n = static_cast<unsigned>(problem.dimension());
  nlopt::srand(seed);
  nlopt::opt opt(algorithm, n);
  std::vector<double> lower, upper;
  for (const pso::Variable& v : problem.variables) {
    lower.push_back(v.lower);
    upper.push_back(v.upper);
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  Tracker tracker{&problem.fitness, 0, budget, std::numeric_limits<double>::infinity(), Eigen::MatrixXd(1, n)};
  opt.set_min_objective(nlopt_objective, &tracker);
  opt.set_maxeval(static_cast<int>(budget));
  std::vector<double> x = start;
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // forced stop at the budget, or a method giving up (roundoff): the tracked best counts.
  }
  return {tracker.best, tracker.evaluations};
}

#if PSFC_HAVE_PAGMO
// pagmo's CMA-ES calls fitness one point at a time and has no budget of evaluations: this ends
// the run by throwing out of evolve() at the budget, as NLopt's forced_stop does.
struct BudgetSpent {};

// The behaviour objective as a pagmo user-defined problem. pagmo copies its problem into the
// population, so the state it updates is shared.
struct PagmoObjective {
  std::shared_ptr<Tracker> tracker;
  std::vector<double> lower, upper;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    Tracker& t = *tracker;
    if (t.evaluations >= t.budget) throw BudgetSpent{};
    for (std::size_t d = 0; d < x.size(); ++d) t.row(0, static_cast<Eigen::Index>(d)) = x[d];
    (*t.objective)(t.row, t.value);
    t.best = std::min(t.best, t.value(0));
    ++t.evaluations;
    return {t.value(0)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lower, upper}; }
};

// pagmo2's CMA-ES (Hansen 2006), its default learning rates, the population size Hansen
// recommends (4 + floor(3 ln n)), the box enforced (force_bounds), and the tolerance exits off so
// that every run spends the whole budget like the other methods. The first population is the
// base point and lambda - 1 uniform points (all within the budget); the search starts at its best.
RunResult run_cmaes(const pso::Problem& problem, const std::vector<double>& start, std::size_t budget,
                    std::uint64_t seed, double sigma0) {
  const std::size_t n = problem.dimension();
  auto tracker = std::make_shared<Tracker>(
      Tracker{&problem.fitness, 0, budget, std::numeric_limits<double>::infinity(), Eigen::MatrixXd(1, n)});
  PagmoObjective udp{tracker, {}, {}};
  for (const pso::Variable& v : problem.variables) {
    udp.lower.push_back(v.lower);
    udp.upper.push_back(v.upper);
  }
  const auto lambda = static_cast<std::size_t>(4.0 + std::floor(3.0 * std::log(static_cast<double>(n))));
  const auto pagmo_seed = static_cast<unsigned>(seed);
  try {
    pagmo::population population(pagmo::problem(udp), 0u, pagmo_seed);
    population.push_back(start);
    pagmo::detail::random_engine_type engine(pagmo_seed);
    while (population.size() < lambda) population.push_back(pagmo::random_decision_vector(population.get_problem(), engine));
    const auto generations = static_cast<unsigned>(budget / lambda + 1);  // more than the budget allows
    const pagmo::cmaes cmaes(generations, -1, -1, -1, -1, sigma0, 0.0, 0.0, false, true, pagmo_seed);
    (void)cmaes.evolve(population);
  } catch (const BudgetSpent&) {
  }
  return {tracker->best, tracker->evaluations};
}
#endif

RunResult run_libpso(const pso::Problem& problem, const run::Stage& stage, const cdb::RuleTable& base,
                     std::size_t budget, std::uint64_t seed) {
  pso::Options options = run::swarm_options(stage, base);
  options.seed = seed;
  options.stopping.max_evaluations = budget;
  options.stopping.max_iterations = budget;  // the budget ends the run
  const pso::Result r = pso::minimize(problem, options);
  return {r.best_fitness, r.evaluations};
}

}  // namespace

CLI::App* add_behaviours_command(CLI::App& app, BehavioursOptions& o) {
  CLI::App* cmd = app.add_subcommand("behaviours", "libpso vs NLopt (and pagmo2's CMA-ES) on an experiment's continuous behaviour objective");
  std::vector<std::string> method_names{"libpso"};
  for (const auto& [name, algorithm] : nlopt_methods()) method_names.push_back(name);
#if PSFC_HAVE_PAGMO
  method_names.push_back(kCmaes);
  cmd->add_option("--cmaes-sigma0", o.cmaes_sigma0,
                  "CMA-ES's initial step, as a share of each parameter's range (pagmo's default 0.5)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
#endif
  cmd->add_option("experiment", o.experiment, "single-stage experiment tuning behaviours only (\"bbcs\": \"none\")")
      ->required();
  cmd->add_option("--budget", o.budget, "objective evaluations per run")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--seeds", o.seeds, "runs per method (seeds first-seed .. first-seed + N - 1)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--first-seed", o.first_seed, "first seed")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--methods", o.methods, "methods to run")->capture_default_str()->check(CLI::IsMember(method_names));
  cmd->add_option("--threads", o.threads, "OpenMP threads, >= 1 (default: all cores; the results do not depend on it)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--json", o.json, "print one JSON object: problem, methods (median, best, worst, runs)");
  return cmd;
}

int run_behaviours(const BehavioursOptions& o) {
  run::ExperimentOverrides overrides;
  overrides.threads = o.threads;
  const run::Experiment e = run::load_experiment(o.experiment, overrides);
  if (e.staged || e.stages.size() != 1 || !e.stages.front().coding.is_none() || e.stages.front().behaviours.empty()) {
    throw std::invalid_argument("behaviours: " + e.file.string() +
                                " must be a single stage that tunes behaviour parameters only (\"bbcs\": \"none\", "
                                "\"behaviours\": [...]), e.g. experiments/behaviours-baseline.json");
  }
  const run::Stage& stage = e.stages.front();
  run::WorldCache worlds;
  const auto objective = std::make_shared<run::StageObjective>(stage, e.base_table, worlds.get(stage.fields),
                                                                 std::vector<run::WorldPtr>{}, eval::Weights{}, e.threads);
  const pso::Problem problem = run::stage_problem(stage, [objective](const Eigen::Ref<const Eigen::MatrixXd>& x,
                                                                     Eigen::Ref<Eigen::VectorXd> f) { (*objective)(x, f); });
  const std::vector<double> start = run::base_position(stage, e.base_table);
  const bool progress = isatty(STDERR_FILENO) != 0;

  nlohmann::json methods = nlohmann::json::object();
  const std::size_t total = o.methods.size() * o.seeds;
  std::size_t done = 0;
  for (const std::string& method : o.methods) {
    std::vector<double> bests;
    nlohmann::json runs = nlohmann::json::array();
    for (std::uint64_t seed = o.first_seed; seed < o.first_seed + o.seeds; ++seed) {
      if (progress)
        std::fprintf(stderr, "\r[%zu/%zu] %s seed %llu        ", ++done, total, method.c_str(),
                     static_cast<unsigned long long>(seed));
      RunResult r;
      if (method == "libpso") {
        r = run_libpso(problem, stage, e.base_table, o.budget, seed);
      } else if (method == kCmaes) {
#if PSFC_HAVE_PAGMO
        r = run_cmaes(problem, start, o.budget, seed, o.cmaes_sigma0);
#else
        throw std::invalid_argument("behaviours: CMAES needs a build with pagmo2 (libpagmo-dev, PSFC_PAGMO)");
#endif
      } else {
        r = run_nlopt(nlopt_methods().at(method), problem, start, o.budget, seed);
      }
      bests.push_back(r.best);
      runs.push_back({{"seed", seed}, {"best", r.best}, {"evaluations", r.evaluations}});
    }
    methods[method] = {{"median", tools::median(bests)},
                       {"best", *std::min_element(bests.begin(), bests.end())},
                       {"worst", *std::max_element(bests.begin(), bests.end())},
                       {"runs", runs}};
  }
  if (progress) std::fprintf(stderr, "\r%60s\r", "");
  double best_other = std::numeric_limits<double>::infinity();
  std::string best_other_name;
  for (const auto& [name, m] : methods.items()) {
    if (name != "libpso" && m["median"].get<double>() < best_other) {
      best_other = m["median"];
      best_other_name = name;
    }
  }
  nlohmann::json out = {{"experiment", e.file.generic_string()},
                        {"experiment_hash", e.hash},
                        {"parameters", stage.behaviours.dimension()},
                        {"fields", stage.fields.size()},
                        {"base_objective", objective->base_objective()},
                        {"budget", o.budget},
                        {"seeds", o.seeds},
                        {"first_seed", o.first_seed},
                        {"swarm", pso::to_json(run::swarm_options(stage, e.base_table))},
                        {"cmaes_sigma0", o.cmaes_sigma0},
                        {"methods", methods}};
  if (methods.contains("libpso") && !best_other_name.empty()) {
    out["best_baseline"] = best_other_name;
    out["libpso_median_at_or_below_best_baseline"] = methods["libpso"]["median"].get<double>() <= best_other;
  }
  if (o.json) {
    std::cout << out.dump(1) << "\n";
    return 0;
  }
  std::printf("behaviour objective of %s: %zu parameters, %zu fields, base %.6f; budget %zu, seeds %llu..%llu\n",
              e.file.string().c_str(), stage.behaviours.dimension(), stage.fields.size(), objective->base_objective(),
              o.budget, static_cast<unsigned long long>(o.first_seed),
              static_cast<unsigned long long>(o.first_seed + o.seeds - 1));
  std::printf("%-14s %14s %14s %14s\n", "method", "median", "best", "worst");
  for (const auto& [name, m] : methods.items()) {
    std::printf("%-14s %14.6f %14.6f %14.6f\n", name.c_str(), m["median"].get<double>(), m["best"].get<double>(),
                m["worst"].get<double>());
  }
  if (out.contains("best_baseline")) {
    std::printf("libpso's median is %s the best baseline's (%s)\n",
                out["libpso_median_at_or_below_best_baseline"].get<bool>() ? "at or below" : "above",
                out["best_baseline"].get<std::string>().c_str());
  }
  return 0;
}

}  // namespace psfc::baseline
