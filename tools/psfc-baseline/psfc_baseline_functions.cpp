// psfc-baseline functions: libpso and five NLopt methods on shifted sphere, Rosenbrock,
// Rastrigin, Ackley and Griewank at the same evaluation budget; median and best final error
// over the seeds (errors below 1e-8 count as 0, the CEC protocol), and libpso's bookkeeping
// cost per evaluation on a trivial 30-D objective.

#include "psfc_baseline_functions.hpp"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <psfc/pso/pso.hpp>

#include "statistics.hpp"

namespace psfc::baseline {
namespace {

namespace pso = psfc::pso;

// --- the benchmark functions: classic definitions and bounds, minimum 0 at the shift ---------

/// One shifted benchmark function f(x) = g(x − o) on the box [−bound, bound]^D.
struct TestFunction {
  std::string name;
  double bound;                                    // half-width of the box
  double (*g)(const double* z, std::size_t dim);   // the unshifted function, minimum 0 at z = 0
  double z_offset;                                 // Rosenbrock's minimum is at z = 1: z = x − o + 1
};

double sphere(const double* z, std::size_t n) {
  double s = 0.0;
  for (std::size_t d = 0; d < n; ++d) s += z[d] * z[d];
  return s;
}

double rosenbrock(const double* z, std::size_t n) {
  double s = 0.0;
  for (std::size_t d = 0; d + 1 < n; ++d) {
    const double a = z[d] * z[d] - z[d + 1], b = z[d] - 1.0;
    s += 100.0 * a * a + b * b;
  }
  return s;
}

double rastrigin(const double* z, std::size_t n) {
  double s = 10.0 * static_cast<double>(n);
  for (std::size_t d = 0; d < n; ++d) s += z[d] * z[d] - 10.0 * std::cos(2.0 * std::numbers::pi * z[d]);
  return s;
}

double ackley(const double* z, std::size_t n) {
  double sq = 0.0, cs = 0.0;
  for (std::size_t d = 0; d < n; ++d) {
    sq += z[d] * z[d];
    cs += std::cos(2.0 * std::numbers::pi * z[d]);
  }
  const double inv_n = 1.0 / static_cast<double>(n);
  return -20.0 * std::exp(-0.2 * std::sqrt(sq * inv_n)) - std::exp(cs * inv_n) + 20.0 + std::numbers::e;
}

double griewank(const double* z, std::size_t n) {
  double s = 0.0, p = 1.0;
  for (std::size_t d = 0; d < n; ++d) {
    s += z[d] * z[d];
    p *= std::cos(z[d] / std::sqrt(static_cast<double>(d + 1)));
  }
  return 1.0 + s / 4000.0 - p;
}

const std::vector<TestFunction>& test_functions() {
  static const std::vector<TestFunction> all{
      {"sphere", 100.0, sphere, 0.0},        {"rosenbrock", 30.0, rosenbrock, 1.0},
      {"rastrigin", 5.12, rastrigin, 0.0},   {"ackley", 32.768, ackley, 0.0},
      {"griewank", 600.0, griewank, 0.0}};
  return all;
}

/// The fixed shift: o_d = 0.6·bound·(2·frac((d + 1)·φ⁻¹) − 1), a golden-ratio sequence that
/// spreads the optimum over ±60 % of the box, away from the centre (where DIRECT starts).
std::vector<double> shift_of(const TestFunction& f, std::size_t dim) {
  std::vector<double> o(dim);
  for (std::size_t d = 0; d < dim; ++d) {
    const double t = std::fmod(0.6180339887498949 * static_cast<double>(d + 1), 1.0);
    o[d] = 0.6 * f.bound * (2.0 * t - 1.0);
  }
  return o;
}

/// f(x) with the shift applied, using a caller-provided scratch buffer for z.
struct Shifted {
  const TestFunction* f;
  std::vector<double> o;
  double operator()(const double* x, double* z) const {
    const std::size_t n = o.size();
    for (std::size_t d = 0; d < n; ++d) z[d] = x[d] - o[d] + f->z_offset;
    return f->g(z, n);
  }
};

double cec_error(double e) { return e < 1e-8 ? 0.0 : e; }

// --- the methods ---------------------------------------------------------------------------

pso::Options pso_options(const FunctionsOptions& o) {
  pso::Options options;  // the library's defaults unless --pso-velocity / --pso-topology
  if (const auto v = pso::from_string<pso::VelocityRule>(o.pso_velocity)) options.velocity = *v;
  if (const auto t = pso::from_string<pso::Topology>(o.pso_topology)) options.topology = *t;
  if (options.velocity == pso::VelocityRule::inertia) options.inertia = pso::InertiaSchedule::linear;
  if (o.pso_velocity_clamp >= 0.0) options.velocity_clamp = o.pso_velocity_clamp;
  if (o.pso_cognitive >= 0.0) options.cognitive = o.pso_cognitive;
  if (o.pso_social >= 0.0) options.social = o.pso_social;
  if (o.pso_refresh_gap > 0) options.refresh_gap = o.pso_refresh_gap;
  return options;
}

double run_libpso(const Shifted& f, std::size_t dim, double bound, const FunctionsOptions& o, std::uint64_t seed) {
  std::vector<double> z(dim);
  const auto batch = [&](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> fit) {
    std::vector<double> row(dim);
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      for (std::size_t d = 0; d < dim; ++d) row[d] = x(i, static_cast<Eigen::Index>(d));
      fit(i) = f(row.data(), z.data());
    }
  };
  pso::Options options = pso_options(o);  // nothing tuned per function
  options.swarm_size = o.swarm;
  options.seed = seed;
  options.stopping.max_evaluations = o.budget;
  return pso::minimize(pso::Problem::box(dim, -bound, bound, batch), options).best_fitness;
}

}  // namespace

const std::map<std::string, nlopt::algorithm>& nlopt_methods() {
  static const std::map<std::string, nlopt::algorithm> all{{"GN_CRS2_LM", nlopt::GN_CRS2_LM},
                                                           {"GN_ISRES", nlopt::GN_ISRES},
                                                           {"GN_ESCH", nlopt::GN_ESCH},
                                                           {"GN_DIRECT_L", nlopt::GN_DIRECT_L},
                                                           {"LN_SBPLX", nlopt::LN_SBPLX}};
  return all;
}

namespace {

struct NloptTracker {
  const Shifted* f;
  std::vector<double> z;
  std::size_t evaluations = 0, budget = 0;
  double best = std::numeric_limits<double>::infinity();
};

double nlopt_objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto* t = static_cast<NloptTracker*>(data);
  const double v = (*t->f)(x, t->z.data());
  (void)n;
  if (t->evaluations < t->budget) t->best = std::min(t->best, v);  // the best within the budget
  if (++t->evaluations >= t->budget) throw nlopt::forced_stop();
  return v;
}

double run_nlopt(nlopt::algorithm algorithm, const Shifted& f, std::size_t dim, double bound,
                 const FunctionsOptions& o, std::uint64_t seed) {
  nlopt::srand(seed);
  nlopt::opt opt(algorithm, static_cast<unsigned>(dim));
  opt.set_lower_bounds(std::vector<double>(dim, -bound));
  opt.set_upper_bounds(std::vector<double>(dim, bound));
  NloptTracker tracker{&f, std::vector<double>(dim), 0, o.budget};
  opt.set_min_objective(nlopt_objective, &tracker);
  opt.set_maxeval(static_cast<int>(o.budget));
  // A random start for the local method (and the methods that use one), from the same seed.
  pso::Random random(seed);
  std::vector<double> x(dim);
  for (auto& xi : x) xi = random.uniform(-bound, bound);
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // forced stop at the budget, or a method giving up (roundoff): the tracked best counts.
  }
  return tracker.best;
}

using psfc::tools::median;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Overhead {
  double cpu_ns = 0.0;   // CPU time of the run per evaluation, least of five runs
  double wall_ns = 0.0;  // wall time of the run per evaluation, least of five runs
};

Overhead overhead_ns_per_eval(const FunctionsOptions& o) {
  // A trivial 30-D objective: nearly all the time is libpso's own bookkeeping. The CPU time of
  // this thread for the whole run (construction included) over its evaluations, the least of
  // five runs, is the figure: on a shared machine wall time also counts the time other
  // processes held the core (measured under load 4 to 6: wall 1.3 to 1.6 times the CPU time).
  const auto trivial = [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    f = x.col(0);
  };
  Overhead least{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (int repeat = 0; repeat < 5; ++repeat) {
    pso::Options options = pso_options(o);
    options.swarm_size = o.swarm;
    options.seed = static_cast<std::uint64_t>(repeat) + 1;
    options.stopping.max_evaluations = o.overhead_evaluations;
    const double cpu_start = thread_cpu_s();
    const auto wall_start = std::chrono::steady_clock::now();
    const pso::Result r = pso::minimize(pso::Problem::box(30, -100.0, 100.0, trivial), options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const double cpu = thread_cpu_s() - cpu_start;
    const auto evaluations = static_cast<double>(r.evaluations);
    least.cpu_ns = std::min(least.cpu_ns, cpu * 1e9 / evaluations);
    least.wall_ns = std::min(least.wall_ns, wall * 1e9 / evaluations);
  }
  return least;
}

}  // namespace

CLI::App* add_functions_command(CLI::App& app, FunctionsOptions& o) {
  CLI::App* cmd = app.add_subcommand("functions", "libpso vs NLopt on shifted benchmark functions");
  std::vector<std::string> function_names, method_names{"libpso"};
  for (const auto& f : test_functions()) function_names.push_back(f.name);
  for (const auto& [name, algorithm] : nlopt_methods()) method_names.push_back(name);
  cmd->add_option("--budget", o.budget, "fitness evaluations per run")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--swarm", o.swarm, "libpso swarm size")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--seeds", o.seeds, "runs per case (seeds first-seed .. first-seed + N - 1)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--first-seed", o.first_seed, "first seed (another range checks a choice made on seeds 1..N)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o.json, "print one JSON object: cases, overhead_ns_per_eval (CPU) and overhead_wall_ns_per_eval");
  cmd->add_option("--functions", o.functions, "functions to run")->capture_default_str()->check(CLI::IsMember(function_names));
  cmd->add_option("--dims", o.dims, "dimensions to run")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--methods", o.methods, "methods to run")->capture_default_str()->check(CLI::IsMember(method_names));
  cmd->add_option("--pso-velocity", o.pso_velocity, "libpso velocity rule (default: the library's)")
      ->check(CLI::IsMember(pso::name_list<pso::VelocityRule>()));
  cmd->add_option("--pso-topology", o.pso_topology, "libpso topology (default: the library's)")
      ->check(CLI::IsMember(pso::name_list<pso::Topology>()));
  cmd->add_option("--pso-velocity-clamp", o.pso_velocity_clamp,
                  "libpso velocity clamp as a fraction of the range, 0 = none (default: the library's)");
  cmd->add_option("--pso-cognitive", o.pso_cognitive, "libpso cognitive coefficient c1 (default: the rule's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--pso-social", o.pso_social, "libpso social coefficient c2 (default: the rule's)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--pso-refresh-gap", o.pso_refresh_gap,
                  "libpso comprehensive_learning refreshing gap m (default: the library's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--overhead-evaluations", o.overhead_evaluations,
                  "evaluations of the trivial 30-D run that measures libpso's cost per evaluation")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return cmd;
}

int run_functions(const FunctionsOptions& o) {
  const bool progress = isatty(STDERR_FILENO) != 0;
  struct Case {
    std::string function, method;
    std::size_t dim;
    double median, best;
  };
  std::vector<Case> cases;
  const std::size_t total = o.functions.size() * o.dims.size() * o.methods.size() * o.seeds;
  std::size_t done = 0;
  for (const auto& f : test_functions()) {
    if (std::find(o.functions.begin(), o.functions.end(), f.name) == o.functions.end()) continue;
    for (const std::size_t dim : o.dims) {
      const Shifted shifted{&f, shift_of(f, dim)};
      for (const auto& method : o.methods) {
        std::vector<double> errors;
        for (std::uint64_t seed = o.first_seed; seed < o.first_seed + o.seeds; ++seed) {
          if (progress)
            std::fprintf(stderr, "\r[%zu/%zu] %s %zu-D %s seed %llu        ", ++done, total, f.name.c_str(), dim,
                         method.c_str(), static_cast<unsigned long long>(seed));
          const double best = method == "libpso"
                                  ? run_libpso(shifted, dim, f.bound, o, seed)
                                  : run_nlopt(nlopt_methods().at(method), shifted, dim, f.bound, o, seed);
          errors.push_back(cec_error(best));  // f* = 0 for every function
        }
        cases.push_back({f.name, method, dim, median(errors), *std::min_element(errors.begin(), errors.end())});
      }
    }
  }
  if (progress) std::fprintf(stderr, "\r[overhead] trivial 30-D objective, %zu evaluations        ", o.overhead_evaluations);
  const Overhead overhead = overhead_ns_per_eval(o);
  if (progress) std::fprintf(stderr, "\r%60s\r", "");

  // libpso against the best NLopt median of the same (function, dim).
  std::size_t compared = 0, at_or_below = 0;
  for (const auto& c : cases) {
    if (c.method != "libpso") continue;
    double best_nlopt = std::numeric_limits<double>::infinity();
    for (const auto& other : cases)
      if (other.method != "libpso" && other.function == c.function && other.dim == c.dim)
        best_nlopt = std::min(best_nlopt, other.median);
    if (!std::isfinite(best_nlopt)) continue;
    ++compared;
    at_or_below += c.median <= best_nlopt;
  }

  if (o.json) {
    nlohmann::json out;
    out["budget"] = o.budget;
    out["swarm"] = o.swarm;
    out["seeds"] = o.seeds;
    out["cases"] = nlohmann::json::array();
    for (const auto& c : cases)
      out["cases"].push_back({{"function", c.function}, {"dim", c.dim}, {"method", c.method}, {"median", c.median},
                              {"best", c.best}});
    out["libpso_at_or_below_best_nlopt"] = {{"cases", at_or_below}, {"of", compared}};
    out["overhead_ns_per_eval"] = overhead.cpu_ns;
    out["overhead_wall_ns_per_eval"] = overhead.wall_ns;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("budget %zu evaluations, libpso swarm %zu, %zu seeds; final error f(best) - f*, < 1e-8 counts as 0\n\n",
              o.budget, o.swarm, o.seeds);
  std::printf("| function | dim | method | median | best |\n|---|---:|---|---:|---:|\n");
  for (const auto& c : cases)
    std::printf("| %s | %zu | %s | %.4g | %.4g |\n", c.function.c_str(), c.dim, c.method.c_str(), c.median, c.best);
  std::printf("\nlibpso median at or below the best NLopt median: %zu of %zu cases\n", at_or_below, compared);
  std::printf("libpso bookkeeping: %.1f ns CPU time per evaluation, %.1f ns wall time (trivial 30-D objective, "
              "swarm %zu, %zu evaluations)\n",
              overhead.cpu_ns, overhead.wall_ns, o.swarm, o.overhead_evaluations);
  return 0;
}

}  // namespace psfc::baseline
