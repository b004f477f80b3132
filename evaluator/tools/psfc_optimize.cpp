// psfc-optimize EXPERIMENT.json: optimises the fuzzy context rules of one bbc (or of every
// stage of a staged experiment, each on the table built so far) with libpso, scored by the
// evaluator's batch fitness, and writes the rule table and the per-iteration CSV log.
//
// Exit status: 0 done, 1 a failure while running, 2 bad input or command line (nothing
// written), 130 / 143 interrupted by SIGINT / SIGTERM after writing a checkpoint.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "exit_status.hpp"
#include <nlohmann/json.hpp>

#include "psfc/cdb/controller.hpp"
#include "psfc/io/atomic_file.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/experiment.hpp"
#include "psfc/pso/pso.hpp"
#include "checkpoint.hpp"
#include "progress.hpp"
#include "stage_objective.hpp"
#include "tool_info.hpp"

namespace {

namespace fs = std::filesystem;
namespace cdb = psfc::cdb;
namespace io = psfc::io;
namespace eval = psfc::eval;
namespace pso = psfc::pso;
namespace tools = psfc::tools;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage =
    "usage: psfc-optimize EXPERIMENT.json [--seed N] [--threads N] [--output TABLE] [--log CSV] "
    "[--resume CHECKPOINT] [--quiet] (see --help)";

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int signal) {
  g_signal = signal;
  std::signal(signal, SIG_DFL);  // a second one ends the process at once
}

struct Args {
  std::string experiment;
  std::optional<std::uint64_t> seed;
  std::optional<int> threads;
  std::string output, log, resume;
  bool quiet = false;
};

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// The log holds no wall time, so an interrupted and resumed run writes the same bytes.
constexpr const char* kLogHeader = "stage,bbc,iteration,evaluations,cache_hits,best,mean,diversity,inertia\n";

std::string log_row(std::size_t stage, int bbc, const pso::IterationRecord& r) {
  std::ostringstream row;
  row << stage << ',' << bbc << ',' << r.iteration << ',' << r.evaluations << ',' << r.cache_hits << ','
      << number(r.best) << ',' << number(r.mean) << ',' << number(r.diversity) << ',' << number(r.inertia) << '\n';
  return row.str();
}

std::string relative_path(const fs::path& p, const fs::path& to_dir) {
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  const fs::path base = fs::absolute(to_dir.empty() ? fs::path(".") : to_dir, ec);
  const fs::path rel = abs.lexically_relative(base);
  return rel.empty() ? abs.generic_string() : rel.generic_string();
}

nlohmann::json weights_json(const eval::Weights& w) {
  return {{"c1", w.c1}, {"c2", w.c2}, {"c3", w.c3}, {"c4", w.c4}};
}

// Sum of the terms over fields, in field order (the batch evaluator's order).
eval::FitnessTerms summed(const std::vector<eval::FieldScore>& scores) {
  eval::FitnessTerms t;
  for (const auto& s : scores) {
    t.time += s.terms.time;
    t.way += s.terms.way;
    t.coll += s.terms.coll;
    t.wall += s.terms.wall;
    t.total += s.terms.total;
  }
  return t;
}

nlohmann::json terms_json(const eval::FitnessTerms& t) {
  return {{"time", t.time}, {"way", t.way}, {"coll", t.coll}, {"wall", t.wall}};
}

void write_outputs(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  io::write_file_atomically(path, text);
}

std::string shell_quote(const std::string& s) {
  if (s.find_first_of(" '\"\\$`") == std::string::npos) return s;
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

int run(const Args& args) {
  const Clock::time_point started = Clock::now();
  eval::ExperimentOverrides overrides;
  overrides.seed = args.seed;
  overrides.threads = args.threads;

  // Everything is read and checked before anything is written.
  eval::Experiment e = eval::load_experiment(args.experiment, overrides);
  if (!args.output.empty()) e.output.table = args.output;
  if (!args.log.empty()) e.output.log = args.log;
  std::optional<tools::Checkpoint> checkpoint;
  if (!args.resume.empty()) checkpoint = tools::read_checkpoint(args.resume, e);
  tools::WorldCache worlds;
  std::vector<std::vector<tools::WorldPtr>> stage_worlds;
  for (const eval::Stage& s : e.stages) stage_worlds.push_back(worlds.get(s.field_files));
  std::vector<tools::WorldPtr> protected_worlds;
  if (e.evaluation) protected_worlds = worlds.get(e.evaluation->field_files);
  const eval::Weights protected_weights = e.evaluation ? e.evaluation->weights : eval::Weights{};
  const fs::path table_dir = e.output.table.parent_path();
  const fs::path checkpoint_path = e.output.table.string() + ".checkpoint.json";

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  const bool terminal = isatty(STDERR_FILENO) != 0;
  tools::Progress progress(!args.quiet, terminal);
  if (!args.quiet) {
    std::cout << "psfc-optimize: " << e.file.string() << " (" << e.hash.substr(0, 19) << "…), "
              << e.stages.size() << (e.stages.size() == 1 ? " stage" : " stages") << ", seed "
              << e.stages.front().seed << (checkpoint ? ", resumed at stage " + std::to_string(checkpoint->stage + 1) : "")
              << std::endl;
  }

  cdb::RuleTable table = checkpoint ? checkpoint->table : e.base_table;
  nlohmann::json stages_done = checkpoint ? checkpoint->stages_done : nlohmann::json::array();
  std::string log = checkpoint ? checkpoint->log : std::string(kLogHeader);
  const double elapsed_before_s = checkpoint ? checkpoint->elapsed_s : 0.0;
  std::size_t total_iterations = 0, iterations_before = 0;
  for (std::size_t k = 0; k < e.stages.size(); ++k) {
    total_iterations += e.stages[k].swarm.iterations;
    if (checkpoint && k < checkpoint->stage) iterations_before += e.stages[k].swarm.iterations;
  }
  std::size_t iterations_here = 0;
  std::size_t all_evaluations = 0, all_cache_hits = 0;
  for (const auto& s : stages_done) {
    all_evaluations += s.at("evaluations").get<std::size_t>();
    all_cache_hits += s.at("cache_hits").get<std::size_t>();
  }

  auto elapsed_s = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  auto write_checkpoint = [&](std::size_t stage, const nlohmann::json& swarm_state) {
    const nlohmann::json c = {{"format", tools::kCheckpointFormat},
                              {"version", tools::kCheckpointVersion},
                              {"experiment", e.file.string()},
                              {"experiment_hash", e.hash},
                              {"stage", stage},
                              {"swarm", swarm_state},
                              {"table", cdb::to_json(table)},
                              {"stages_done", stages_done},
                              {"log", log},
                              {"elapsed_s", elapsed_before_s + elapsed_s()}};
    write_outputs(checkpoint_path, c.dump() + "\n");
    progress.break_line();
    std::string resume = "psfc-optimize " + shell_quote(args.experiment);
    if (args.seed) resume += " --seed " + std::to_string(*args.seed);
    if (!args.output.empty()) resume += " --output " + shell_quote(args.output);
    if (!args.log.empty()) resume += " --log " + shell_quote(args.log);
    resume += " --resume " + shell_quote(checkpoint_path.string());
    std::cerr << "psfc-optimize: interrupted (" << (g_signal == SIGTERM ? "SIGTERM" : "SIGINT")
              << "); checkpoint written to " << checkpoint_path.string() << "\n"
              << "psfc-optimize: to continue: " << resume << "\n";
    return g_signal == SIGTERM ? 143 : 130;
  };

  // Test hook: deliver a real signal to this process after N iterations, so the tests can
  // interrupt at an exact point (PSFC_TEST_INTERRUPT_AFTER=N, PSFC_TEST_INTERRUPT_SIGNAL=TERM).
  std::size_t interrupt_after = 0;
  int interrupt_signal = SIGINT;
  if (const char* n = std::getenv("PSFC_TEST_INTERRUPT_AFTER")) interrupt_after = std::strtoull(n, nullptr, 10);
  if (const char* sig = std::getenv("PSFC_TEST_INTERRUPT_SIGNAL"); sig && std::string(sig) == "TERM") interrupt_signal = SIGTERM;

  const std::size_t first_stage = checkpoint ? checkpoint->stage : 0;
  for (std::size_t k = first_stage; k < e.stages.size(); ++k) {
    const eval::Stage& stage = e.stages[k];
    const Clock::time_point stage_started = Clock::now();
    auto objective = std::make_shared<tools::StageObjective>(stage, table, stage_worlds[k], protected_worlds,
                                                             protected_weights, e.threads);
    pso::Problem problem = pso::Problem::integer(static_cast<std::size_t>(cdb::particle_length(stage.bbc)), -1, 1,
                                                 [objective](const Eigen::Ref<const Eigen::MatrixXd>& x,
                                                             Eigen::Ref<Eigen::VectorXd> f) { (*objective)(x, f); });
    const pso::Options options = eval::swarm_options(stage, table);
    std::optional<pso::Swarm> swarm;
    if (checkpoint && k == checkpoint->stage && !checkpoint->swarm.is_null()) {
      // read_checkpoint has checked the state against this stage already.
      swarm.emplace(pso::Swarm::from_state(problem, options, checkpoint->swarm));
    } else {
      swarm.emplace(problem, options);
    }
    const std::size_t evaluations_at_start = swarm->evaluations();
    while (!swarm->done()) {
      const pso::IterationRecord& record = swarm->step();
      log += log_row(k, stage.bbc, record);
      ++iterations_here;
      const double stage_s = std::chrono::duration<double>(Clock::now() - stage_started).count();
      const double per_iteration_s = elapsed_s() / static_cast<double>(iterations_here);
      const std::size_t done_iterations = iterations_before + record.iteration;
      tools::ProgressState p;
      p.stage = k;
      p.stage_count = e.stages.size();
      p.bbc = stage.bbc;
      p.iteration = record.iteration;
      p.iterations = stage.swarm.iterations;
      p.best = record.best;
      p.evaluations_per_s = stage_s > 0 ? static_cast<double>(record.evaluations - evaluations_at_start) / stage_s : 0.0;
      p.seconds_left = per_iteration_s * static_cast<double>(total_iterations > done_iterations ? total_iterations - done_iterations : 0);
      progress.update(p, swarm->done());
      if (interrupt_after != 0 && iterations_here == interrupt_after) std::raise(interrupt_signal);
      if (g_signal != 0 && !swarm->done()) return write_checkpoint(k, swarm->state_json());
    }
    iterations_before += stage.swarm.iterations;

    // The stage's result: the best codes in the table, and what they score.
    const pso::Result result = swarm->result();
    std::vector<int> codes(static_cast<std::size_t>(result.best_position.size()));
    for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = static_cast<int>(result.best_position(static_cast<Eigen::Index>(i)));
    const cdb::BbcRules rules = cdb::bbc_rules_from_particle(stage.bbc, codes);
    table.bbcs[static_cast<std::size_t>(stage.bbc)] = rules;
    const cdb::Controller controller(table);
    const eval::BatchOptions batch = tools::batch_options(stage, e.threads);
    const auto scores = eval::evaluate_table(stage_worlds[k], controller, stage.weights, batch);
    const eval::FitnessTerms terms = summed(scores);

    nlohmann::json codes_json = nlohmann::json::object();
    nlohmann::json rules_json = nlohmann::json::array();
    for (int b = 0; b < cdb::kBehaviourCount; ++b) {
      const auto behaviour = static_cast<cdb::Behaviour>(b);
      if (!cdb::is_active(stage.bbc, behaviour)) continue;
      const cdb::RuleCode& code = rules.codes[static_cast<std::size_t>(b)];
      codes_json[std::string(cdb::behaviour_name(behaviour))] = std::vector<int>(code.begin(), code.end());
      rules_json.push_back(cdb::describe_rule(behaviour, code));
    }
    nlohmann::json fields = nlohmann::json::array();
    for (std::size_t i = 0; i < scores.size(); ++i) {
      fields.push_back({{"field", scores[i].field},
                        {"file", relative_path(stage.field_files[i], table_dir)},
                        {"fitness", scores[i].terms.total}});
    }
    stages_done.push_back({{"stage", k},
                           {"name", stage.name},
                           {"file", relative_path(stage.file, table_dir)},
                           {"bbc", stage.bbc},
                           {"seed", stage.seed},
                           {"weights", weights_json(stage.weights)},
                           {"fields", fields},
                           {"fitness", terms.total},
                           {"terms", terms_json(terms)},
                           {"objective", result.best_fitness},
                           {"base_objective", objective->base_objective()},
                           {"evaluations", result.evaluations},
                           {"cache_hits", result.cache_hits},
                           {"iterations", result.records.size()},
                           {"stop_reason", pso::to_string(result.stop_reason)},
                           {"codes", codes_json},
                           {"rules", rules_json}});
    all_evaluations += result.evaluations;
    all_cache_hits += result.cache_hits;
    if (!args.quiet) {
      const double stage_s = std::chrono::duration<double>(Clock::now() - stage_started).count();
      std::printf("stage %zu/%zu %s (bbc%d) on %zu fields: fitness %.6f (base %.6f, objective %.6f)\n", k + 1,
                  e.stages.size(), stage.name.c_str(), stage.bbc, scores.size(), terms.total,
                  objective->base_objective(), result.best_fitness);
      std::printf("  terms: time %.6f  way %.6f  coll %g  wall %.6f   (c1..c4 = %g %g %g %g)\n", terms.time,
                  terms.way, terms.coll, terms.wall, stage.weights.c1, stage.weights.c2, stage.weights.c3,
                  stage.weights.c4);
      for (const auto& rule : rules_json) std::printf("  %s\n", rule.get<std::string>().c_str());
      std::printf("  %zu distinct evaluations, %zu cache hits, %zu iterations (%s), %.1f s\n", result.evaluations,
                  result.cache_hits, result.records.size(), std::string(pso::to_string(result.stop_reason)).c_str(),
                  stage_s);
      std::fflush(stdout);
    }
    if (g_signal != 0 && k + 1 < e.stages.size()) return write_checkpoint(k + 1, nullptr);
  }

  // Provenance: what made this table (paths relative to the table's folder). No wall time: the
  // same experiment and seed give the same bytes, also after an interruption and --resume (the
  // summary line below prints the time).
  const double wall_time_s = elapsed_before_s + elapsed_s();
  nlohmann::json provenance = {{"tool", "psfc-optimize"},
                               {"tool_version", tools::tool_version()},
                               {"git_commit", tools::git_commit()},
                               {"experiment", relative_path(e.file, table_dir)},
                               {"experiment_hash", e.hash},
                               {"seed", e.stages.front().seed},
                               {"evaluations", all_evaluations},
                               {"cache_hits", all_cache_hits},
                               {"stages", stages_done}};
  if (e.stages.size() == 1) {
    provenance["fitness"] = stages_done[0]["fitness"];
    provenance["terms"] = stages_done[0]["terms"];
    provenance["weights"] = stages_done[0]["weights"];
  }
  if (e.evaluation) {
    const cdb::Controller controller(table);
    const auto scores = eval::evaluate_table(protected_worlds, controller, e.evaluation->weights,
                                             tools::batch_options(e.stages.back(), e.threads));
    nlohmann::json fields = nlohmann::json::array();
    for (std::size_t i = 0; i < scores.size(); ++i) {
      fields.push_back({{"field", scores[i].field},
                        {"file", relative_path(e.evaluation->field_files[i], table_dir)},
                        {"fitness", scores[i].terms.total}});
    }
    const eval::FitnessTerms terms = summed(scores);
    provenance["evaluation"] = {{"weights", weights_json(e.evaluation->weights)}, {"fields", fields}};
    provenance["fitness"] = terms.total;
    provenance["terms"] = terms_json(terms);
    provenance["weights"] = weights_json(e.evaluation->weights);
  }
  table.name = e.name;
  table.provenance = provenance;
  if (table_dir.empty() == false) fs::create_directories(table_dir);
  cdb::save_rule_table(table, e.output.table);
  write_outputs(e.output.log, log);
  if (!args.quiet) {
    std::printf("wrote %s and %s (%zu distinct evaluations, %zu cache hits, %.1f s)\n", e.output.table.c_str(),
                e.output.log.c_str(), all_evaluations, all_cache_hits, wall_time_s);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psfc-optimize: optimise fuzzy context rules (one bbc, or every stage of an experiment) "
               "with particle swarm optimisation"};
  app.set_version_flag("--version", "psfc-optimize " + tools::tool_version());
  Args args;
  app.add_option("experiment", args.experiment, "experiment JSON (SPEC §7), e.g. experiments/bbc7.json")
      ->required()
      ->check(CLI::ExistingFile);
  std::optional<std::int64_t> seed;
  app.add_option("--seed", seed, "seed of the swarm (stage k of a staged experiment gets seed + k)")
      ->check(psfc::tools::whole_number_at_least(0));
  app.add_option("--threads", args.threads,
                 "OpenMP threads, >= 1 (default: the experiment's \"threads\", else all cores; the result does not depend on it)")
      ->check(psfc::tools::whole_number_at_least(1));
  app.add_option("--output", args.output, "rule table to write (default: the experiment's output.table)");
  app.add_option("--log", args.log, "per-iteration CSV log to write (default: the experiment's output.log)");
  app.add_option("--resume", args.resume, "continue from a checkpoint written on SIGINT/SIGTERM")
      ->check(CLI::ExistingFile);
  app.add_flag("--quiet,-q", args.quiet, "no progress and no summary, only errors");
  if (const auto status = psfc::tools::parse_command_line(app, argc, argv, "psfc-optimize", kUsage)) return *status;
  if (seed) args.seed = static_cast<std::uint64_t>(*seed);
  return psfc::tools::run_tool("psfc-optimize", kUsage, args.experiment, [&] { return run(args); });
}
