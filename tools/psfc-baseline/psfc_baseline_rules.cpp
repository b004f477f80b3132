// psfc-baseline rules: exhaustive optima and the rule-search methods at equal budgets on the
// real fitness (issue 6). See psfc_baseline_rules.hpp.

#include "psfc_baseline_rules.hpp"

#include "command_line.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>

#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/pso/pso.hpp"
#include "rule_search.hpp"
#include "psfc/run/stage_objective.hpp"
#include "psfc/run/build_info.hpp"
#include "statistics.hpp"

namespace psfc::baseline {
namespace {

namespace cdb = psfc::cdb;
namespace io = psfc::io;
namespace eval = psfc::eval;
namespace run = psfc::run;
namespace pso = psfc::pso;
namespace tools = psfc::tools;
using Clock = std::chrono::steady_clock;

constexpr pso::VelocityRule kRules[] = {pso::VelocityRule::inertia, pso::VelocityRule::constriction,
                                        pso::VelocityRule::spso2011, pso::VelocityRule::comprehensive_learning};
constexpr pso::Topology kTopologies[] = {pso::Topology::global_best, pso::Topology::ring, pso::Topology::von_neumann,
                                         pso::Topology::adaptive_random};

// The experiment's swarm without the local search and the mutation: the paper's PSO, the
// reference that shows what the two integer steps add (issue 6).
constexpr const char* kPlainDefault = "default:plain";

std::string variant_name(pso::VelocityRule rule, pso::Topology topology) {
  return "pso:" + std::string(pso::to_string(rule)) + ":" + std::string(pso::to_string(topology));
}

struct Optimum {
  double fitness = 0.0;
  std::vector<int> codes;
  std::size_t count = 0;
  std::size_t evaluated = 0;  // vectors enumerated
  double seconds = 0.0;       // enumeration time
  std::string source;         // "exhaustive" or the file it was read from
};

nlohmann::json rules_in_words(int bbc, const std::vector<int>& codes) {
  return cdb::describe_bbc_rules(bbc, cdb::bbc_rules_from_particle(bbc, codes));
}

// The optimum of a committed `rules --exhaustive --json` output, for this very experiment.
Optimum read_optimum(const std::string& file, const run::Experiment& e, std::size_t dimension) {
  const nlohmann::json doc = io::read_json_file(file);
  const auto hash = doc.find("experiment_hash");
  if (!doc.is_object() || hash == doc.end() || !hash->is_string())
    throw io::InputError(file, "/experiment_hash", "expected the experiment hash string of a `psfc-baseline rules --exhaustive --json` output");
  if (hash->get<std::string>() != e.hash)
    throw io::InputError(file, "/experiment_hash",
                          "the optimum was computed for " + hash->get<std::string>() + ", " + e.file.string() +
                              " is now " + e.hash + " (re-run --exhaustive)");
  const auto opt = doc.find("optimum");
  if (opt == doc.end() || !opt->is_object()) throw io::InputError(file, "/optimum", "expected an object");
  Optimum o;
  if (!opt->contains("fitness") || !(*opt)["fitness"].is_number())
    throw io::InputError(file, "/optimum/fitness", "expected a number");
  o.fitness = (*opt)["fitness"].get<double>();
  if (!opt->contains("count") || !(*opt)["count"].is_number_unsigned() || (*opt)["count"].get<std::size_t>() == 0)
    throw io::InputError(file, "/optimum/count", "expected a positive integer");
  o.count = (*opt)["count"].get<std::size_t>();
  const auto codes = opt->find("codes");
  if (codes == opt->end() || !codes->is_array() || codes->size() != dimension)
    throw io::InputError(file, "/optimum/codes", "expected an array of " + std::to_string(dimension) + " codes");
  for (std::size_t i = 0; i < dimension; ++i) {
    const auto& c = (*codes)[i];
    if (!c.is_number_integer() || c.get<int>() < -1 || c.get<int>() > 1)
      throw io::InputError(file, "/optimum/codes/" + std::to_string(i), "expected -1, 0 or 1");
    o.codes.push_back(c.get<int>());
  }
  o.evaluated = opt->value("evaluated", std::size_t{0});
  o.seconds = opt->value("seconds", 0.0);
  o.source = file;
  return o;
}

using tools::median;

struct MethodSummary {
  std::string method;
  std::vector<tools::RunRecord> runs;
  double median = 0.0, best = 0.0, median_evaluations = 0.0;
  std::optional<double> success_rate;            // unset: no optimum known
  std::optional<double> median_evals_to_optimum;  // over the runs that reached it; unset: none did
};

MethodSummary summarise(std::string method, std::vector<tools::RunRecord> runs, bool optimum_known) {
  MethodSummary s;
  s.method = std::move(method);
  std::vector<double> best, used, to_optimum;
  for (const auto& r : runs) {
    best.push_back(r.best_fitness);
    used.push_back(static_cast<double>(r.evaluations));
    if (r.evaluations_to_target) to_optimum.push_back(static_cast<double>(*r.evaluations_to_target));
  }
  s.median = median(best);
  s.best = *std::min_element(best.begin(), best.end());
  s.median_evaluations = median(used);
  if (optimum_known) s.success_rate = static_cast<double>(to_optimum.size()) / static_cast<double>(runs.size());
  if (!to_optimum.empty()) s.median_evals_to_optimum = median(to_optimum);
  s.runs = std::move(runs);
  return s;
}

nlohmann::json or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return text;
}

nlohmann::json machine() {
  utsname u{};
  uname(&u);
  double load[3] = {0, 0, 0};
  const int n = getloadavg(load, 3);
  return {{"system", std::string(u.sysname) + " " + u.release},
          {"arch", u.machine},
          {"cores", sysconf(_SC_NPROCESSORS_ONLN)},
          {"load_average_1_5_15_min_at_start", n == 3 ? nlohmann::json({load[0], load[1], load[2]}) : nlohmann::json(nullptr)}};
}

/// One redrawn line on a terminal; plain lines (one per finished method) otherwise.
class RulesProgress {
 public:
  explicit RulesProgress(bool terminal) : terminal_(terminal) {}
  void line(const std::string& text, bool done) {
    if (terminal_) {
      std::fprintf(stderr, "\r%s\033[K", text.c_str());
      if (done) std::fputc('\n', stderr);
    } else if (done) {
      std::fprintf(stderr, "psfc-baseline rules: %s\n", text.c_str());
    }
    std::fflush(stderr);
  }
  bool terminal() const noexcept { return terminal_; }

 private:
  bool terminal_;
};

}  // namespace

const std::vector<std::string>& rules_method_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"default", kPlainDefault};
    for (auto rule : kRules)
      for (auto topology : kTopologies) n.push_back(variant_name(rule, topology));
    for (const auto& [name, algorithm] : tools::nlopt_algorithms()) n.push_back(name);
    n.push_back("random");
    return n;
  }();
  return names;
}

CLI::App* add_rules_command(CLI::App& app, RulesOptions& o) {
  CLI::App* cmd = app.add_subcommand("rules", "exhaustive optimum and rule-search methods at equal budgets (issue 6)");
  cmd->add_option("experiment", o.experiment, "single-stage experiment JSON, e.g. experiments/bbc1.json")
      ->required()
      ->check(CLI::ExistingFile);
  CLI::Option* exhaustive = cmd->add_flag("--exhaustive", o.exhaustive, "enumerate all 3^n code vectors first (ground truth)");
  cmd->add_option("--exhaustive-limit", o.exhaustive_limit, "refuse --exhaustive beyond this many vectors")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--optimum", o.optimum_file, "take the optimum from a committed `rules --exhaustive --json` output")
      ->check(CLI::ExistingFile)
      ->excludes(exhaustive);
  cmd->add_option("--budget", o.budget, "distinct evaluations per run")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--seeds", o.seeds, "runs per method (seeds first-seed .. first-seed + N - 1; 0 = only the enumeration)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--first-seed", o.first_seed, "first seed (11 checks a choice made on seeds 1..10)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--methods", o.methods, "methods to run (default: all)")->check(CLI::IsMember(rules_method_names()));
  cmd->add_option("--threads", o.threads, "OpenMP threads, >= 1 (default: all cores; the results do not depend on it)")
      ->check(tools::whole_number_at_least(1));
  cmd->add_flag("--json", o.json, "print one JSON object: methods, optimum, runs, provenance");
  return cmd;
}

int run_rules(const RulesOptions& o) {
  const Clock::time_point started = Clock::now();
  const std::string date = utc_now();
  const nlohmann::json host = machine();
  run::ExperimentOverrides overrides;
  overrides.threads = o.threads;
  const run::Experiment e = run::load_experiment(o.experiment, overrides);
  if (e.staged || e.stages.size() != 1)
    throw RulesMisuse("rules: " + e.file.string() + " is a staged experiment (" + std::to_string(e.stages.size()) +
                      " stages); give one of its single-bbc stage files, e.g. experiments/bbc7.json");
  const run::Stage& stage = e.stages.front();
  const auto n = static_cast<std::size_t>(cdb::particle_length(stage.bbc));
  const double space = std::pow(3.0, static_cast<double>(n));
  if (o.exhaustive && space > static_cast<double>(o.exhaustive_limit)) {
    char count[64];
    std::snprintf(count, sizeof count, "%.0f", space);
    throw RulesMisuse("rules --exhaustive: bbc" + std::to_string(stage.bbc) + " has " + std::to_string(n) +
                      " codes, 3^" + std::to_string(n) + " = " + count + " evaluations, beyond the limit of " +
                      std::to_string(o.exhaustive_limit) + " (--exhaustive-limit)");
  }
  std::optional<Optimum> optimum;
  if (!o.optimum_file.empty()) optimum = read_optimum(o.optimum_file, e, n);

  // The exact objective psfc-optimize minimises for this stage (no evaluation fields: single).
  run::WorldCache worlds;
  const auto objective = std::make_shared<run::StageObjective>(stage, e.base_table, worlds.get(stage.fields),
                                                                 std::vector<run::WorldPtr>{}, eval::Weights{}, e.threads);
  const pso::BatchFitness direct = [objective](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    (*objective)(x, f);
  };
  // Rollouts without sonar noise are a pure function of the codes: one memo for all runs.
  const bool noisy = stage.sonar_noise_std_m > 0.0;
  tools::CodeMemo memo(direct, !noisy);
  const std::vector<int> base_codes =
      cdb::particle_from_bbc_rules(stage.bbc, e.base_table.bbcs[static_cast<std::size_t>(stage.bbc)]);
  RulesProgress progress(isatty(STDERR_FILENO) != 0);

  if (o.exhaustive) {
    const Clock::time_point t0 = Clock::now();
    pso::ExhaustiveOptions options;
    options.batch_size = 256;
    options.max_points = o.exhaustive_limit;
    options.keep_values = memo.enabled();
    if (progress.terminal())
      options.progress = [&](const pso::ExhaustiveProgress& p) {
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        const double rate = s > 0 ? static_cast<double>(p.evaluated) / s : 0.0;
        char text[160];
        std::snprintf(text, sizeof text, "[exhaustive] %zu/%zu  best %.6f  %.0f eval/s", p.evaluated, p.total,
                      p.best_fitness, rate);
        progress.line(text, p.evaluated == p.total);
      };
    pso::ExhaustiveResult r = pso::exhaustive_minimize(run::stage_problem(stage.bbc, direct), options);
    Optimum x;
    x.fitness = r.best_fitness;
    for (Eigen::Index d = 0; d < r.best_position.size(); ++d) x.codes.push_back(static_cast<int>(r.best_position(d)));
    x.count = r.best_count;
    x.evaluated = r.evaluated;
    x.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    x.source = "exhaustive";
    optimum = x;
    if (!progress.terminal())
      progress.line("exhaustive: " + std::to_string(r.evaluated) + " vectors in " + std::to_string(x.seconds) + " s", true);
    memo.preload(std::move(r.values));
  }

  tools::SearchProblem problem;
  problem.dimension = n;
  problem.base_codes = base_codes;
  problem.budget = o.budget;
  if (optimum) problem.target = optimum->fitness;
  problem.objective = std::ref(memo);

  const std::vector<std::string>& methods = o.methods.empty() ? rules_method_names() : o.methods;
  std::vector<MethodSummary> summaries;
  if (o.seeds > 0) {
    std::size_t done = 0;
    const std::size_t total = methods.size() * o.seeds;
    for (const std::string& method : methods) {
      std::vector<tools::RunRecord> runs;
      for (std::uint64_t seed = o.first_seed; seed < o.first_seed + o.seeds; ++seed) {
        tools::RunRecord r;
        const auto nlopt_it = std::find_if(tools::nlopt_algorithms().begin(), tools::nlopt_algorithms().end(),
                                           [&](const auto& a) { return a.first == method; });
        if (method == "random") {
          r = tools::run_random(problem, seed);
        } else if (nlopt_it != tools::nlopt_algorithms().end()) {
          r = tools::run_nlopt(nlopt_it->second, problem, seed);
        } else {
          pso::Options options = run::swarm_options(stage, e.base_table);  // the experiment's swarm
          if (method == kPlainDefault) {
            options.local_search_stall = 0;
            options.mutation_probability = 0.0;
            options.mutation_centre = pso::MutationCentre::position;
          }
          for (auto rule : kRules)
            for (auto topology : kTopologies)
              if (method == variant_name(rule, topology)) {
                options.velocity = rule;
                options.topology = topology;
              }
          r = tools::run_libpso(method, options, problem, seed);
        }
        ++done;
        if (progress.terminal()) {
          char text[200];
          std::snprintf(text, sizeof text, "[%zu/%zu] %s seed %llu: %.6f after %zu evaluations (objective scored %zu)",
                        done, total, method.c_str(), static_cast<unsigned long long>(seed), r.best_fitness,
                        r.evaluations, memo.computed());
          progress.line(text, false);
        }
        runs.push_back(std::move(r));
      }
      summaries.push_back(summarise(method, std::move(runs), optimum.has_value()));
      const MethodSummary& s = summaries.back();
      char text[200];
      std::snprintf(text, sizeof text, "%s: median %.6f, best %.6f", method.c_str(), s.median, s.best);
      progress.line(text, true);
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - started).count();

  if (o.json) {
    nlohmann::json out;
    out["experiment"] = e.file.generic_string();
    out["experiment_hash"] = e.hash;
    out["bbc"] = stage.bbc;
    out["dimension"] = n;
    out["budget"] = o.budget;
    out["seeds"] = nlohmann::json::array();
    for (std::uint64_t seed = o.first_seed; seed < o.first_seed + o.seeds; ++seed) out["seeds"].push_back(seed);
    out["base_codes"] = base_codes;
    out["base_fitness"] = objective->base_objective();
    out["memo"] = memo.enabled();
    out["methods"] = nlohmann::json::array();
    for (const auto& s : summaries) {
      nlohmann::json m = {{"method", s.method},
                          {"median", s.median},
                          {"best", s.best},
                          {"success_rate", or_null(s.success_rate)},
                          {"median_evals_to_optimum", or_null(s.median_evals_to_optimum)},
                          {"median_evaluations", s.median_evaluations},
                          {"deterministic", s.method == "GN_DIRECT_L"}};
      m["runs"] = nlohmann::json::array();
      for (const auto& r : s.runs)
        m["runs"].push_back({{"seed", r.seed},
                             {"best", r.best_fitness},
                             {"codes", r.best_codes},
                             {"evaluations", r.evaluations},
                             {"evals_to_optimum", r.evaluations_to_target ? nlohmann::json(*r.evaluations_to_target)
                                                                          : nlohmann::json(nullptr)}});
      out["methods"].push_back(m);
    }
    if (optimum) {
      out["optimum"] = {{"fitness", optimum->fitness},
                        {"codes", optimum->codes},
                        {"rules", rules_in_words(stage.bbc, optimum->codes)},
                        {"count", optimum->count},
                        {"evaluated", optimum->evaluated},
                        {"seconds", optimum->seconds},
                        {"source", optimum->source}};
    }
    out["objective_evaluations"] = (optimum && optimum->source == "exhaustive" ? optimum->evaluated : 0) + memo.computed();
    out["memo_lookups"] = memo.looked_up();
    out["seconds"] = seconds;
    out["provenance"] = {{"tool", "psfc-baseline rules"},
                         {"tool_version", run::tool_version()},
                         {"git_commit", run::git_commit()},
                         {"command", o.command_line},
                         {"date", date},
                         {"threads", e.threads},
                         {"machine", host}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }

  std::printf("%s (%s…): bbc%d, %zu codes, base objective %.6f\n", e.file.string().c_str(), e.hash.substr(0, 19).c_str(),
              stage.bbc, n, objective->base_objective());
  if (optimum) {
    std::printf("optimum (%s", optimum->source.c_str());
    if (optimum->evaluated) std::printf(", %zu vectors in %.1f s", optimum->evaluated, optimum->seconds);
    std::printf("): fitness %.6f, %zu vector%s share%s it; the first:\n", optimum->fitness, optimum->count,
                optimum->count == 1 ? "" : "s", optimum->count == 1 ? "s" : "");
    for (const auto& rule : rules_in_words(stage.bbc, optimum->codes)) std::printf("  %s\n", rule.get<std::string>().c_str());
  } else {
    std::printf("optimum unknown (no --exhaustive or --optimum): success rates n/a\n");
  }
  if (!summaries.empty()) {
    std::printf("\nbudget %zu distinct evaluations per run, seeds %llu..%llu\n\n", o.budget,
                static_cast<unsigned long long>(o.first_seed), static_cast<unsigned long long>(o.first_seed + o.seeds - 1));
    std::printf("| method | median | best | success rate | median evals to optimum | median evals used |\n"
                "|---|---:|---:|---:|---:|---:|\n");
    for (const auto& s : summaries) {
      char success[32] = "n/a", to_optimum[32] = "n/a";
      if (s.success_rate) std::snprintf(success, sizeof success, "%.0f %%", 100.0 * *s.success_rate);
      if (s.median_evals_to_optimum) std::snprintf(to_optimum, sizeof to_optimum, "%.0f", *s.median_evals_to_optimum);
      std::printf("| %s | %.6f | %.6f | %s | %s | %.0f |\n", s.method.c_str(), s.median, s.best, success, to_optimum,
                  s.median_evaluations);
    }
  }
  std::printf("\nobjective scored %zu times (memo %s, %zu lookups), %.1f s\n",
              (optimum && optimum->source == "exhaustive" ? optimum->evaluated : 0) + memo.computed(),
              memo.enabled() ? "on" : "off: sonar noise", memo.looked_up(), seconds);
  return 0;
}

}  // namespace psfc::baseline
