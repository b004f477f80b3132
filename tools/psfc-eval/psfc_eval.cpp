// psfc-eval TABLE [FIELD.json...]: runs a rule table (a file, or "sfcr" by name) on fields and
// prints per field the fitness (eq. 5) and its terms, as a table or as JSON; optionally draws
// per field the trajectory and the behaviour weights over time (PNG); --fll DIR exports the
// table's four behaviours (its tuned "behaviour_parameters", else the defaults) as fuzzylite
// FLL engines, with or without fields to run on.
//
// Exit status: 0 done, 1 a failure while running, 2 bad input or command line.
//
// Under mpirun (built with PSFC_MPI) every rank reads the same inputs and rolls out its share of
// the fields (psfc/mpi/table.hpp); rank 0 alone prints and writes, exactly what one process
// would.

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "exit_status.hpp"
#include "session.hpp"
#include <nlohmann/json.hpp>

#include "pictures.hpp"
#include "psfc/eval/trace.hpp"
#include "psfc/io/atomic_file.hpp"
#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/fll.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/eval/rollout.hpp"
#include "psfc/run/stage_objective.hpp"
#include "psfc/run/build_info.hpp"
#if PSFC_HAVE_MPI
#include "mpi_ranks.hpp"
#include "psfc/mpi/table.hpp"
#endif

namespace {

namespace fs = std::filesystem;
namespace cdb = psfc::cdb;
namespace io = psfc::io;
namespace eval = psfc::eval;
namespace run = psfc::run;
namespace tools = psfc::tools;

constexpr const char* kUsage =
    "usage: psfc-eval TABLE|sfcr [FIELD.json...] [--experiment EXPERIMENT.json] [--weights c1,c2,c3,c4] "
    "[--set NAME] [--json] [--pictures DIR] [--trace DIR] [--fll DIR] [--noise STD] [--noise-seed N] [--threads N] "
    "(see --help)";

struct Args {
  std::string table;
  std::vector<std::string> fields;
  std::string experiment;
  std::vector<double> weights;
  bool json = false;
  std::string pictures;
  std::string trace;
  std::string fll;
  std::string set;
  std::optional<double> noise_std_m;
  std::uint64_t noise_seed = 1;
  int threads = 0;  // 0: not given, all cores
  double mpi_timeout_s = 120.0;
  std::string mpi_test_input;  // hidden, for the tests
};

cdb::RuleTable load_table(const std::string& name) {
  const auto names = cdb::named_table_names();
  for (const auto& n : names) {
    if (n == name) return cdb::named_table(name);
  }
  if (fs::is_directory(name)) throw io::InputError(name, "", "expected a rule-table file, got a directory");
  if (!fs::is_regular_file(name)) {
    throw io::InputError(name, "", "no such rule-table file (and not a named table: sfcr)");
  }
  return cdb::load_rule_table(name);
}

int reached_targets(const eval::RolloutOutcome& outcome) {
  int n = 0;
  for (int t = 0; t < outcome.target_count; ++t) n += outcome.targets[static_cast<std::size_t>(t)].reached ? 1 : 0;
  return n;
}

// DIR/obs.fll, lwall.fll, rwall.fll, goal.fll: the behaviours the table drives.
void export_fll(const cdb::RuleTable& table, const fs::path& dir) {
  fs::create_directories(dir);
  const cdb::Controller controller(table);
  for (int b = 0; b < cdb::kBehaviourCount; ++b) {
    const std::string name(cdb::kBehaviourNames[static_cast<std::size_t>(b)]);
    io::write_file_atomically(dir / (name + ".fll"), cdb::to_fll(controller.behaviours(), static_cast<cdb::Behaviour>(b)));
  }
}

// Everything psfc-eval reads, checked.
struct Inputs {
  cdb::RuleTable table;
  std::optional<run::Experiment> experiment;
  std::vector<run::FieldSource> sources;
  eval::Weights weights;
  run::WorldCache cache;
  std::vector<run::WorldPtr> worlds;
  eval::BatchOptions options;
};

void read_inputs(const Args& args, const std::string& table_file, Inputs& in) {
  in.table = load_table(table_file);
  std::optional<run::Experiment>& experiment = in.experiment;
  if (!args.experiment.empty()) experiment = run::load_experiment(args.experiment);

  std::vector<run::FieldSource>& sources = in.sources;
  for (const std::string& f : args.fields) sources.push_back({f, nullptr});
  const run::Evaluation* set = nullptr;
  if (!args.set.empty()) {
    if (!experiment) throw CLI::ValidationError("--set names a field set of an experiment: give --experiment too");
    const auto it = experiment->sets.find(args.set);
    if (it == experiment->sets.end()) {
      std::string known;
      for (const auto& [name, unused] : experiment->sets) known += (known.empty() ? "\"" : ", \"") + name + "\"";
      throw CLI::ValidationError("--set: " + experiment->file.string() + " has no set \"" + args.set + "\"" +
                                 (known.empty() ? " (it has no \"sets\")" : " (its sets: " + known + ")"));
    }
    set = &it->second;
    if (sources.empty()) sources = set->fields;
  }
  if (sources.empty() && experiment) sources = run::evaluation_fields(*experiment);
  if (sources.empty()) throw CLI::ValidationError("no fields: give FIELD.json files or --experiment");

  eval::Weights& weights = in.weights;
  if (!args.weights.empty()) {
    weights = {args.weights[0], args.weights[1], args.weights[2], args.weights[3]};
  } else if (set != nullptr) {
    weights = set->weights;
  } else if (experiment) {
    weights = run::evaluation_weights(*experiment);
  }

  in.worlds = in.cache.get(sources);
  eval::BatchOptions& options = in.options;
  options.threads = args.threads;
  if (experiment && experiment->stages.size() == 1) {
    options = run::batch_options(experiment->stages.front(), args.threads);
  }
  // Sonar noise for a robustness check: every field under its own draws, keyed by the seed.
  if (args.noise_std_m) {
    options.rollout.noise.std_m = *args.noise_std_m;
    options.rollout.noise.seed = args.noise_seed;
  }
}

using Session = psfc::tools::Session;

// --fll: the files, and one line unless --json.
void write_fll(const Args& args, const cdb::RuleTable& table) {
  export_fll(table, args.fll);
  if (!args.json) {
    std::printf("fll: %s/{obs,lwall,rwall,goal}.fll (%s behaviours)\n", args.fll.c_str(),
                table.behaviours ? "the table's tuned" : "the default");
  }
}

int evaluate(const Args& args, Session& session) {
  if (!args.fll.empty() && args.fields.empty() && args.experiment.empty()) {  // an export alone
    if (session.rank() == 0) write_fll(args, load_table(args.table));
    return 0;
  }
  Inputs in;
#if PSFC_HAVE_MPI
  if (session.active()) {
    session.timeout_s = args.mpi_timeout_s;
    std::string table_file = args.table;
    if (const auto status = tools::read_on_every_rank(session, "psfc-eval", kUsage, args.table, [&] {
          tools::apply_test_input(args.mpi_test_input, session, table_file);
          read_inputs(args, table_file, in);
          return 0;
        })) {
      return *status;
    }
  } else {
    read_inputs(args, args.table, in);
  }
#else
  read_inputs(args, args.table, in);
#endif
  const cdb::RuleTable& table = in.table;
  const std::vector<run::FieldSource>& sources = in.sources;
  const eval::Weights& weights = in.weights;
  const std::vector<run::WorldPtr>& worlds = in.worlds;
  const eval::BatchOptions& options = in.options;
  const cdb::Controller controller(table);
#if PSFC_HAVE_MPI
  const std::vector<eval::FieldScore> scores = session.active()
                                                   ? psfc::mpi::evaluate_table(session, worlds, controller, weights, options)
                                                   : eval::evaluate_table(worlds, controller, weights, options);
#else
  const std::vector<eval::FieldScore> scores = eval::evaluate_table(worlds, controller, weights, options);
#endif
  if (session.rank() != 0) return 0;  // rank 0 prints and writes
  if (!args.fll.empty()) write_fll(args, table);

  double total = 0.0;
  for (const auto& s : scores) total += s.terms.total;
  const std::string table_name = args.table == "sfcr" ? "SFCR" : (table.name.empty() ? args.table : table.name);

  if (args.json) {
    nlohmann::json out = {{"table", args.table},
                          {"weights", {{"c1", weights.c1}, {"c2", weights.c2}, {"c3", weights.c3}, {"c4", weights.c4}}}};
    nlohmann::json fields = nlohmann::json::array();
    for (std::size_t i = 0; i < scores.size(); ++i) {
      const auto& s = scores[i];
      fields.push_back({{"field", s.field},
                        {"file", sources[i].label()},
                        {"targets", s.outcome.target_count},
                        {"reached_targets", reached_targets(s.outcome)},
                        {"steps", s.outcome.steps},
                        {"fitness", s.terms.total},
                        {"time", s.terms.time},
                        {"way", s.terms.way},
                        {"coll", s.terms.coll},
                        {"wall", s.terms.wall},
                        {"reached", s.reached_all}});
    }
    out["fields"] = fields;
    out["total"] = total;
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("%s on %zu fields, weights c1..c4 = %g %g %g %g\n", table_name.c_str(), scores.size(), weights.c1,
                weights.c2, weights.c3, weights.c4);
    // One width for the name column of every row, so the numbers line up under their headers.
    std::size_t name_width = std::max(std::strlen("field"), std::strlen("total"));
    for (const auto& s : scores) name_width = std::max(name_width, s.field.size());
    const int w = static_cast<int>(name_width);
    std::printf("%-*s %10s %8s %8s %6s %9s  %s\n", w, "field", "fitness", "time", "way", "coll", "wall", "reached");
    for (const auto& s : scores) {
      std::printf("%-*s %10.4f %8.4f %8.4f %6g %9.4f  %s\n", w, s.field.c_str(), s.terms.total, s.terms.time,
                  s.terms.way, s.terms.coll, s.terms.wall, s.reached_all ? "yes" : "no");
    }
    std::printf("%-*s %10.4f\n", w, "total", total);
  }

  // Pictures and traces replay each field with a recording rollout (the same trajectory: a
  // recording changes nothing the robot does).
  if (!args.pictures.empty() || !args.trace.empty()) {
    if (!args.pictures.empty()) fs::create_directories(args.pictures);
    if (!args.trace.empty()) fs::create_directories(args.trace);
    for (std::size_t i = 0; i < worlds.size(); ++i) {
      eval::Recording recording;
      (void)eval::rollout(*worlds[i], controller, options.rollout, &recording);
      const std::string name = worlds[i]->field.name;
      if (!args.pictures.empty()) {
        const fs::path dir = args.pictures;
        const std::string title = table_name + " on " + name;
        tools::draw_field_picture(worlds[i]->field, recording, scores[i].terms, title, dir / (name + "-path.png"));
        tools::draw_weights_picture(worlds[i]->field, recording, title, dir / (name + "-weights.png"));
      }
      if (!args.trace.empty()) io::write_file_atomically(fs::path(args.trace) / (name + ".csv"), eval::trace_csv(recording));
    }
    if (!args.json && !args.pictures.empty()) std::printf("pictures: %s/<field>-path.png, <field>-weights.png\n", args.pictures.c_str());
    if (!args.json && !args.trace.empty()) std::printf("traces: %s/<field>.csv (one row per step)\n", args.trace.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psfc-eval: run a rule table on fields and report the fitness (eq. 5) and its terms"};
  app.set_version_flag("--version", "psfc-eval " + run::tool_version());
  Args args;
  app.add_option("table", args.table, "rule table JSON, or \"sfcr\" for the single context rules")->required();
  app.add_option("fields", args.fields, "field JSON files (default: the experiment's)");
  app.add_option("--experiment", args.experiment, "take fields and weights from this experiment")
      ->check(CLI::ExistingFile);
  app.add_option("--weights", args.weights, "c1,c2,c3,c4 of eq. 5 (default: the experiment's, else 1,1,1,1)")
      ->delimiter(',')
      ->expected(4)
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--json", args.json, "one JSON object: fields (field, fitness, time, way, coll, wall, reached), total");
  app.add_option("--pictures", args.pictures, "write DIR/<field>-path.png and DIR/<field>-weights.png");
  app.add_option("--trace", args.trace,
                 "write DIR/<field>.csv: one row per simulated step (pose, command, bbc, weights, 16 sonars, "
                 "context inputs, collision, target; columns in the README)");
  app.add_option("--fll", args.fll,
                 "write DIR/obs.fll, lwall.fll, rwall.fll, goal.fll: the table's behaviours as fuzzylite engines "
                 "(alone when no field or experiment is given)");
  app.add_option("--set", args.set, "the fields and weights of the experiment's named set (its \"sets\", e.g. validation, test)");
  app.add_option("--noise", args.noise_std_m, "sonar noise std per echo [m] (default: the experiment's single stage's, else none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--noise-seed", args.noise_seed, "seed of the --noise draws")->capture_default_str();
  app.add_option("--threads", args.threads, "OpenMP threads, >= 1 (default: all cores)")
      ->check(psfc::tools::whole_number_at_least(1));
#if PSFC_HAVE_MPI
  app.add_option("--mpi-timeout", args.mpi_timeout_s, "under mpirun: seconds a rank waits for another before naming it lost")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--mpi-test-input", args.mpi_test_input, "")->group("");  // RANK:PATH (the table), for the tests
  Session session(argc, argv);
#else
  Session session;
#endif
  if (const auto status = psfc::tools::parse_command_line(app, argc, argv, "psfc-eval", kUsage)) return *status;
  return psfc::tools::run_tool("psfc-eval", kUsage, args.table, [&] { return evaluate(args, session); });
}
