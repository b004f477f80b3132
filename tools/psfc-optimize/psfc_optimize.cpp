// psfc-optimize EXPERIMENT.json: optimises the fuzzy context rules of one bbc (or of every
// stage of a staged experiment, each on the table built so far) and writes the rule table and
// the per-iteration CSV log. A front end over psfc::run::StagedRun: the command line, signals,
// the progress display and the files.
//
// Exit status: 0 done, 1 a failure while running, 2 bad input or command line (nothing
// written), 130 / 143 stopped by SIGINT (or --stop-after) / SIGTERM after writing a checkpoint.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "exit_status.hpp"
#include "progress.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/io/atomic_file.hpp"
#include "psfc/run/build_info.hpp"
#include "psfc/run/checkpoint.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/staged_run.hpp"

namespace {

namespace fs = std::filesystem;
namespace run = psfc::run;
namespace tools = psfc::tools;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage =
    "usage: psfc-optimize EXPERIMENT.json [--seed N] [--threads N] [--output TABLE] [--log CSV] "
    "[--resume CHECKPOINT] [--stop-after N] [--quiet] (see --help)";

// The signal that asked to stop (0: none): the handler may do no more than store it. The loop
// below turns it into a checkpoint.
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
  std::size_t stop_after = 0;  // iterations; 0 = run to the end
  bool quiet = false;
};

void write_outputs(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  psfc::io::write_file_atomically(path, text);
}

std::string shell_quote(const std::string& s) {
  if (s.find_first_of(" '\"\\$`") == std::string::npos) return s;
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

void print_stage(const run::StageSummary& s, std::size_t stage_count, double stage_s) {
  std::printf("stage %zu/%zu %s (bbc%s) on %zu fields: fitness %.6f (base %.6f, objective %.6f)\n", s.stage + 1,
              stage_count, s.name.c_str(), s.coding.label().c_str(), s.fields.size(), s.terms.total, s.base_objective,
              s.objective);
  std::printf("  terms: time %.6f  way %.6f  coll %g  wall %.6f   (c1..c4 = %g %g %g %g)\n", s.terms.time, s.terms.way,
              s.terms.coll, s.terms.wall, s.weights.c1, s.weights.c2, s.weights.c3, s.weights.c4);
  for (std::size_t k = 0; k < s.rules.size(); ++k) {
    for (const std::string& rule : psfc::cdb::describe_bbc_rules(s.coding.bbcs()[k], s.rules[k])) {
      std::printf("  %s%s\n", s.coding.is_single() ? "" : ("bbc" + std::to_string(s.coding.bbcs()[k]) + ": ").c_str(),
                  rule.c_str());
    }
  }
  std::printf("  %zu distinct evaluations, %zu cache hits, %zu iterations (%s), %.1f s\n", s.evaluations, s.cache_hits,
              s.iterations, std::string(psfc::pso::to_string(s.stop_reason)).c_str(), stage_s);
  std::fflush(stdout);
}

int optimize(const Args& args) {
  run::ExperimentOverrides overrides;
  overrides.seed = args.seed;
  overrides.threads = args.threads;

  // Everything is read and checked before anything is written.
  run::Experiment e = run::load_experiment(args.experiment, overrides);
  if (!args.output.empty()) e.output.table = args.output;
  if (!args.log.empty()) e.output.log = args.log;
  std::optional<run::Checkpoint> checkpoint;
  if (!args.resume.empty()) checkpoint = run::read_checkpoint(args.resume, e);
  const fs::path checkpoint_path = e.output.table.string() + ".checkpoint.json";
  const std::size_t resumed_at = checkpoint ? checkpoint->stage : 0;
  run::StagedRun staged = checkpoint ? run::StagedRun(e, std::move(*checkpoint)) : run::StagedRun(e);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  const bool terminal = isatty(STDERR_FILENO) != 0;
  tools::Progress progress(!args.quiet, terminal);
  if (!args.quiet) {
    std::cout << "psfc-optimize: " << e.file.string() << " (" << e.hash.substr(0, 19) << "…), " << e.stages.size()
              << (e.stages.size() == 1 ? " stage" : " stages") << ", seed " << e.stages.front().seed
              << (args.resume.empty() ? "" : ", resumed at stage " + std::to_string(resumed_at + 1)) << std::endl;
  }

  // Stops with a checkpoint: on a signal, and after --stop-after iterations as on SIGINT.
  auto stop = [&](const std::string& why) {
    run::save_checkpoint(staged.checkpoint(), e, checkpoint_path);
    progress.break_line();
    std::string resume = "psfc-optimize " + shell_quote(args.experiment);
    if (args.seed) resume += " --seed " + std::to_string(*args.seed);
    if (!args.output.empty()) resume += " --output " + shell_quote(args.output);
    if (!args.log.empty()) resume += " --log " + shell_quote(args.log);
    resume += " --resume " + shell_quote(checkpoint_path.string());
    std::cerr << "psfc-optimize: " << why << "; checkpoint written to " << checkpoint_path.string() << "\n"
              << "psfc-optimize: to continue: " << resume << "\n";
    return g_signal == SIGTERM ? 143 : 130;
  };

  const Clock::time_point started = Clock::now();
  Clock::time_point stage_started = started;
  std::size_t iterations_here = 0;
  while (!staged.done()) {
    const run::StepReport& r = staged.step();
    ++iterations_here;
    const double now_s = std::chrono::duration<double>(Clock::now() - started).count();
    const double stage_s = std::chrono::duration<double>(Clock::now() - stage_started).count();
    tools::ProgressState p;
    p.stage = r.stage;
    p.stage_count = r.stage_count;
    p.bbcs = r.bbcs;
    p.iteration = r.record.iteration;
    p.iterations = r.stage_iterations;
    p.best = r.record.best;
    p.evaluations_per_s = stage_s > 0 ? static_cast<double>(r.stage_evaluations) / stage_s : 0.0;
    p.seconds_left = now_s / static_cast<double>(iterations_here) *
                     static_cast<double>(r.iterations_total > r.iterations_done ? r.iterations_total - r.iterations_done : 0);
    progress.update(p, r.stage_finished);
    if (r.stage_finished) {
      if (!args.quiet) print_stage(staged.stages_done().back(), r.stage_count, stage_s);
      stage_started = Clock::now();
    }
    if (staged.done()) break;
    if (g_signal != 0) return stop(std::string("interrupted (") + (g_signal == SIGTERM ? "SIGTERM" : "SIGINT") + ")");
    if (args.stop_after != 0 && iterations_here == args.stop_after) {
      return stop("stopped after " + std::to_string(args.stop_after) + " iterations (--stop-after)");
    }
  }

  const psfc::cdb::RuleTable& table = staged.result();
  const fs::path table_dir = e.output.table.parent_path();
  if (!table_dir.empty()) fs::create_directories(table_dir);
  psfc::cdb::save_rule_table(table, e.output.table);
  write_outputs(e.output.log, staged.log());
  if (!args.quiet) {
    std::printf("wrote %s and %s (%zu distinct evaluations, %zu cache hits, %.1f s)\n", e.output.table.c_str(),
                e.output.log.c_str(), staged.evaluations(), staged.cache_hits(), staged.elapsed_s());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psfc-optimize: optimise fuzzy context rules (one bbc, or every stage of an experiment) "
               "with particle swarm optimisation"};
  app.set_version_flag("--version", "psfc-optimize " + run::tool_version());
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
  app.add_option("--stop-after", args.stop_after,
                 "stop after this many iterations (of this process) and write a checkpoint, as Ctrl-C would (exit status 130)")
      ->check(psfc::tools::whole_number_at_least(1));
  app.add_flag("--quiet,-q", args.quiet, "no progress and no summary, only errors");
  if (const auto status = psfc::tools::parse_command_line(app, argc, argv, "psfc-optimize", kUsage)) return *status;
  if (seed) args.seed = static_cast<std::uint64_t>(*seed);
  return psfc::tools::run_tool("psfc-optimize", kUsage, args.experiment, [&] { return optimize(args); });
}
