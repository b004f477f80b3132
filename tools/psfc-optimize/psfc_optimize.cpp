// psfc-optimize EXPERIMENT.json: optimises the fuzzy context rules of one bbc (or of every
// stage of a staged experiment, each on the table built so far) and writes the rule table and
// the per-iteration CSV log. A front end over psfc::run::StagedRun: the command line, signals,
// the progress display and the files.
//
// Exit status: 0 done, 1 a failure while running, 2 bad input or command line (nothing
// written), 130 / 143 stopped by SIGINT (or --stop-after) / SIGTERM after writing a checkpoint.
// With --checkpoint-every the checkpoint is also written between iterations, so that what no
// handler sees (SIGKILL, a batch system's hard limit, a lost node, a second signal to mpirun)
// loses at most that much; the run removes it when it completes.
//
// Under mpirun (built with PSFC_MPI) every rank runs this same program on the same experiment:
// each steps its own StagedRun in lockstep and rolls out its share of every batch
// (psfc/mpi/distributor.hpp); rank 0 alone prints and writes. A rank lost mid-run (dead, or
// silent for --mpi-timeout seconds) makes rank 0 write the checkpoint of the last completed
// iteration, and every rank leave with one line and a nonzero status (1, or 143 when mpirun's
// SIGTERM, its answer to a dead rank, comes first).

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <functional>
#include <mutex>
#include <thread>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "exit_status.hpp"
#include "session.hpp"
#include "progress.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/io/atomic_file.hpp"
#include "psfc/run/build_info.hpp"
#include "psfc/run/checkpoint.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/staged_run.hpp"
#if PSFC_HAVE_MPI
#include "mpi_ranks.hpp"
#endif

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

// Under mpirun: a SIGTERM may come twice (from the shell's process group, then from mpirun), and
// a second one must not end a rank before LastCompleted (below) has written the checkpoint: a
// worker ended by a signal makes mpirun SIGKILL every other rank at once.
extern "C" void on_signal_keep(int signal) { g_signal = signal; }

struct Args {
  std::string experiment;
  std::optional<std::uint64_t> seed;
  std::optional<int> threads;
  std::string output, log, resume;
  std::size_t stop_after = 0;  // iterations; 0 = run to the end
  double checkpoint_every_s = 0.0;  // 0 = a checkpoint only when stopped
  bool quiet = false;
  double mpi_timeout_s = 120.0;
  std::string mpi_stats;                   // JSON of the communication (rank 0)
  std::string mpi_test_fault, mpi_test_input;  // hidden, for the tests
};

using Session = psfc::tools::Session;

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
  const std::string searched = s.coding.is_none() ? std::string("behaviours only") : "bbc" + s.coding.label();
  std::printf("stage %zu/%zu %s (%s) on %zu fields: fitness %.6f (base %.6f, objective %.6f)\n", s.stage + 1,
              stage_count, s.name.c_str(), searched.c_str(), s.fields.size(), s.terms.total, s.base_objective,
              s.objective);
  std::printf("  terms: time %.6f  way %.6f  coll %g  wall %.6f   (c1..c4 = %g %g %g %g)\n", s.terms.time, s.terms.way,
              s.terms.coll, s.terms.wall, s.weights.c1, s.weights.c2, s.weights.c3, s.weights.c4);
  if (!s.behaviours.empty()) {
    std::printf("  behaviour parameters tuned: %zu (", s.behaviours.size());
    for (std::size_t k = 0; k < s.behaviours.size() && k < 3; ++k) {
      std::printf("%s%s = %.4g", k ? ", " : "", s.behaviours[k].first.c_str(), s.behaviours[k].second);
    }
    std::printf("%s; all in the table's \"behaviour_parameters\")\n", s.behaviours.size() > 3 ? ", ..." : "");
  }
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

#if PSFC_HAVE_MPI
// A worker rank: the same run in lockstep with rank 0, printing and writing nothing. It ends
// when its run is done, when rank 0 stops the run (status 0: rank 0 reports), or on a fault
// (one line, and out without MPI_Finalize: a peer may be gone).
int follow(run::StagedRun& staged, Session& session) {
  try {
    while (!staged.done()) (void)staged.step();
    return 0;
  } catch (const psfc::mpi::Stopped&) {
    return 0;
  } catch (const psfc::mpi::Interrupted& x) {
    // mpirun signals every rank at once and SIGKILLs the rest as soon as one has exited: this
    // rank lingers so that rank 0 can write the checkpoint first (measured: 21 ms from SIGTERM
    // to SIGKILL when the worker left at once, and no checkpoint).
    std::cerr << "psfc-optimize: " << session.name() << ": " << x.what() << "\n";
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    session.abandon(x.signal == SIGTERM ? 143 : 130);
  } catch (const std::exception& x) {
    std::cerr << "psfc-optimize: " << session.name() << ": " << x.what() << "\n";
    session.abandon(1);
  }
}
#endif

// Rank 0 of a distributed run. mpirun answers Ctrl-C, SIGTERM or a dead rank by sending every
// rank SIGTERM and, a second later (odls_base_sigkill_timeout), SIGKILL: sooner than a batch may
// end. So a thread watches for the signal and writes the checkpoint of the last completed
// iteration at once, while the main thread may still be rolling out. Whoever claims first
// (this thread, or the main thread stopping on its own) is the one that writes.
class LastCompleted {
 public:
  using Write = std::function<void(const run::Checkpoint&, int signal)>;
  explicit LastCompleted(Write write) : write_(std::move(write)), thread_([this] { watch(); }) {}
  ~LastCompleted() {
    quit_ = true;
    thread_.join();
  }
  void set(run::Checkpoint c) {
    const std::lock_guard lock(mutex_);
    last_ = std::move(c);
  }
  void clear() {
    const std::lock_guard lock(mutex_);
    last_.reset();
  }
  /// True for the first caller only.
  bool claim() noexcept { return !claimed_.exchange(true); }

 private:
  void watch() {
    while (!quit_) {
      if (g_signal != 0) {
        const std::lock_guard lock(mutex_);
        if (last_ && claim()) write_(*last_, g_signal);  // ends the process
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  Write write_;
  std::mutex mutex_;
  std::optional<run::Checkpoint> last_;
  std::atomic<bool> claimed_{false}, quit_{false};
  std::thread thread_;
};

int optimize(const Args& args, Session& session) {
  run::ExperimentOverrides overrides;
  overrides.seed = args.seed;
  overrides.threads = args.threads;

  // Everything is read and checked before anything is written: by every rank, which then agree.
  std::optional<run::Experiment> loaded;
  std::optional<run::StagedRun> staged_run;
  fs::path checkpoint_path;
  std::size_t resumed_at = 0;
  run::RunOptions run_options;
#if PSFC_HAVE_MPI
  std::shared_ptr<psfc::mpi::BatchDistributor> distributor;
#endif
  auto read_inputs = [&] {
    std::string experiment_file = args.experiment;
#if PSFC_HAVE_MPI
    if (session.active()) {
      tools::apply_test_input(args.mpi_test_input, session, experiment_file);
      distributor = std::make_shared<psfc::mpi::BatchDistributor>(session, tools::parse_test_fault(args.mpi_test_fault));
      run_options.distributor = distributor;
    }
#endif
    loaded.emplace(run::load_experiment(experiment_file, overrides));
    run::Experiment& e = *loaded;
    if (!args.output.empty()) e.output.table = args.output;
    if (!args.log.empty()) e.output.log = args.log;
    std::optional<run::Checkpoint> checkpoint;
    if (!args.resume.empty()) checkpoint = run::read_checkpoint(args.resume, e);
    checkpoint_path = e.output.table.string() + ".checkpoint.json";
    resumed_at = checkpoint ? checkpoint->stage : 0;
    if (checkpoint) {
      staged_run.emplace(e, std::move(*checkpoint), run_options);
    } else {
      staged_run.emplace(e, run_options);
    }
    return 0;
  };
#if PSFC_HAVE_MPI
  if (session.active()) {
    if (const auto status = tools::read_on_every_rank(session, "psfc-optimize", kUsage, args.experiment, read_inputs)) {
      return *status;
    }
    if (const auto status = tools::agree_on(session, tools::same_as_rank_0(session, "psfc-optimize", loaded->file.string(),
                                                                            loaded->hash))) {
      return *status;
    }
  } else {
    read_inputs();
  }
#else
  read_inputs();
#endif
  const run::Experiment& e = *loaded;
  run::StagedRun& staged = *staged_run;

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
#if PSFC_HAVE_MPI
  session.signal_flag = &g_signal;
  session.timeout_s = args.mpi_timeout_s;
#endif
  const bool distributed = session.size() > 1;
  if (distributed) {
    std::signal(SIGINT, on_signal_keep);
    std::signal(SIGTERM, on_signal_keep);
  }
#if PSFC_HAVE_MPI
  if (session.rank() != 0) return follow(staged, session);
#endif

  const bool terminal = isatty(STDERR_FILENO) != 0;
  tools::Progress progress(!args.quiet, terminal);
  if (!args.quiet) {
    std::cout << "psfc-optimize: " << e.file.string() << " (" << e.hash.substr(0, 19) << "…), " << e.stages.size()
              << (e.stages.size() == 1 ? " stage" : " stages") << ", seed " << e.stages.front().seed
              << (args.resume.empty() ? "" : ", resumed at stage " + std::to_string(resumed_at + 1))
              << (distributed ? ", " + std::to_string(session.size()) + " MPI ranks" : "") << std::endl;
  }

  std::size_t iterations_here = 0;
  // The communication report (rank 0; --mpi-stats also when the run stops early, for benchmarks).
  auto write_stats = [&](bool print) {
#if PSFC_HAVE_MPI
    if (!distributor) return;
    if (print && !args.quiet && distributed) {
      std::printf("%s\n", tools::stats_line(distributor->stats(), iterations_here, session.size()).c_str());
    }
    if (!args.mpi_stats.empty()) {
      write_outputs(args.mpi_stats,
                    tools::stats_json(distributor->stats(), iterations_here, session.size(), e.threads).dump(2) + "\n");
    }
#else
    (void)print;
#endif
  };

  // Stops with a checkpoint: on a signal, and after --stop-after iterations as on SIGINT.
  auto stop = [&](const run::Checkpoint& checkpoint, const std::string& why, int status, bool mid_step = false,
                  bool tell_workers = true) {
    run::save_checkpoint(checkpoint, e, checkpoint_path);
    progress.break_line();
    std::string resume = "psfc-optimize " + shell_quote(args.experiment);
    if (args.seed) resume += " --seed " + std::to_string(*args.seed);
    if (!args.output.empty()) resume += " --output " + shell_quote(args.output);
    if (!args.log.empty()) resume += " --log " + shell_quote(args.log);
    resume += " --resume " + shell_quote(checkpoint_path.string());
    std::cerr << "psfc-optimize: " << why << (mid_step ? "; checkpoint of the last completed iteration written to " : "; checkpoint written to ")
              << checkpoint_path.string() << "\n"
              << "psfc-optimize: to continue: " << resume << "\n";
#if PSFC_HAVE_MPI
    if (distributor && tell_workers) distributor->stop(status);
#else
    (void)tell_workers;
#endif
    return status;
  };
  std::optional<LastCompleted> last_completed;
  // Over MPI a step can fail half-way (a rank lost, a signal): the state before it survives.
  // The one writer; the other path waits for it to end the process.
  auto claimed = [&] {
    if (!last_completed || last_completed->claim()) return true;
    std::this_thread::sleep_for(std::chrono::hours(1));
    return false;
  };
  if (distributed) {
    last_completed.emplace([&](const run::Checkpoint& c, int signal) {
      const std::string name = signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT" : "signal " + std::to_string(signal);
      std::string why = "interrupted (" + name + ")";
#if PSFC_HAVE_MPI
      const int waiting_for = session.waiting_for();
      if (waiting_for >= 0) why += " while waiting for rank " + std::to_string(waiting_for) + " (mpirun ends every rank when one dies)";
#endif
      session.abandon(stop(c, why, signal == SIGTERM ? 143 : 130, true, false));
    });
  }

  const Clock::time_point started = Clock::now();
  Clock::time_point stage_started = started;
  Clock::time_point checkpoint_saved = started;
  bool checkpoint_kept = false;  // written by --checkpoint-every: removed at the end
  while (!staged.done()) {
    std::optional<run::Checkpoint> before;
    if (distributed) {
      before = staged.checkpoint();
      last_completed->set(*before);
    }
#if PSFC_HAVE_MPI
    const run::StepReport* step = nullptr;
    try {
      step = &staged.step();
    } catch (const psfc::mpi::Interrupted& x) {
      if (claimed()) session.abandon(stop(*before, x.what(), x.signal == SIGTERM ? 143 : 130, true));
    } catch (const std::exception& x) {
      if (!distributed) throw;
      if (claimed()) session.abandon(stop(*before, x.what(), 1, true));
    }
    const run::StepReport& r = *step;
#else
    const run::StepReport& r = staged.step();
#endif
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
    if (g_signal != 0 && claimed()) {
      return stop(staged.checkpoint(), std::string("interrupted (") + (g_signal == SIGTERM ? "SIGTERM" : "SIGINT") + ")",
                  g_signal == SIGTERM ? 143 : 130);
    }
    if (args.stop_after != 0 && iterations_here == args.stop_after && claimed()) {
      write_stats(false);
      return stop(staged.checkpoint(), "stopped after " + std::to_string(args.stop_after) + " iterations (--stop-after)", 130);
    }
    if (args.checkpoint_every_s > 0 &&
        std::chrono::duration<double>(Clock::now() - checkpoint_saved).count() >= args.checkpoint_every_s) {
      run::save_checkpoint(staged.checkpoint(), e, checkpoint_path);
      checkpoint_saved = Clock::now();
      checkpoint_kept = true;
    }
  }

  if (last_completed) last_completed->clear();
  const psfc::cdb::RuleTable& table = staged.result();
  const fs::path table_dir = e.output.table.parent_path();
  if (!table_dir.empty()) fs::create_directories(table_dir);
  psfc::cdb::save_rule_table(table, e.output.table);
  write_outputs(e.output.log, staged.log());
  if (checkpoint_kept) {
    std::error_code ignored;  // a checkpoint already gone is what was wanted
    fs::remove(checkpoint_path, ignored);
  }
  if (!args.quiet) {
    std::printf("wrote %s and %s (%zu distinct evaluations, %zu cache hits, %.1f s)\n", e.output.table.c_str(),
                e.output.log.c_str(), staged.evaluations(), staged.cache_hits(), staged.elapsed_s());
  }
  write_stats(true);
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
  app.add_option("--checkpoint-every", args.checkpoint_every_s,
                 "also write the checkpoint every this many seconds, between iterations, so that SIGKILL or a lost "
                 "machine loses at most that much (removed when the run completes; default 0: only when stopped)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet,-q", args.quiet, "no progress and no summary, only errors");
#if PSFC_HAVE_MPI
  app.add_option("--mpi-timeout", args.mpi_timeout_s,
                 "under mpirun: seconds a rank waits for another before naming it lost (rank 0 then writes a checkpoint)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--mpi-stats", args.mpi_stats,
                 "under mpirun: write the communication per iteration (bytes, microseconds) as JSON to this file");
  app.add_option("--mpi-test-fault", args.mpi_test_fault, "")->group("");  // RANK:BATCH:kill|hang, for the tests
  app.add_option("--mpi-test-input", args.mpi_test_input, "")->group("");  // RANK:PATH, for the tests
  Session session(argc, argv);
#else
  Session session;
#endif
  if (const auto status = psfc::tools::parse_command_line(app, argc, argv, "psfc-optimize", kUsage)) return *status;
  if (seed) args.seed = static_cast<std::uint64_t>(*seed);
  return psfc::tools::run_tool("psfc-optimize", kUsage, args.experiment, [&] { return optimize(args, session); });
}
