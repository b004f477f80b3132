#include "psfc/run/staged_run.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/run/build_info.hpp"

namespace psfc::run {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kLogHeader = "stage,bbc,iteration,evaluations,cache_hits,best,mean,diversity,inertia\n";

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string log_row(std::size_t stage, const std::string& bbc, const pso::IterationRecord& r) {
  std::ostringstream row;
  row << stage << ',' << bbc << ',' << r.iteration << ',' << r.evaluations << ',' << r.cache_hits << ','
      << number(r.best) << ',' << number(r.mean) << ',' << number(r.diversity) << ',' << number(r.inertia) << '\n';
  return row.str();
}

// Paths in provenance are relative to the table's folder, so a results folder can move.
std::string relative_path(const fs::path& p, const fs::path& to_dir);

// A generated field has no file: its label names it.
std::string relative_path(const FieldSource& f, const fs::path& to_dir) {
  return f.generated ? f.label() : relative_path(f.file, to_dir);
}

std::string relative_path(const fs::path& p, const fs::path& to_dir) {
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  const fs::path base = fs::absolute(to_dir.empty() ? fs::path(".") : to_dir, ec);
  const fs::path rel = abs.lexically_relative(base);
  return rel.empty() ? abs.generic_string() : rel.generic_string();
}

nlohmann::json weights_json(const eval::Weights& w) { return {{"c1", w.c1}, {"c2", w.c2}, {"c3", w.c3}, {"c4", w.c4}}; }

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

}  // namespace

StagedRun::StagedRun(Experiment experiment, RunOptions options)
    : experiment_(std::move(experiment)), options_(std::move(options)), started_(Clock::now()) {
  for (const Stage& s : experiment_.stages) {
    stage_worlds_.push_back(worlds_.get(s.fields));
    iterations_total_ += s.swarm.stopping.max_iterations;
  }
  if (experiment_.evaluation) protected_worlds_ = worlds_.get(experiment_.evaluation->fields);
  table_ = experiment_.base_table;
  log_ = kLogHeader;
}

StagedRun::StagedRun(Experiment experiment, Checkpoint from, RunOptions options)
    : StagedRun(std::move(experiment), std::move(options)) {
  if (from.stage >= experiment_.stages.size() || from.stages_done.size() != from.stage) {
    throw std::invalid_argument("StagedRun: the checkpoint does not fit this experiment (use read_checkpoint)");
  }
  stage_ = from.stage;
  table_ = std::move(from.table);
  stages_done_ = std::move(from.stages_done);
  log_ = std::move(from.log);
  elapsed_before_s_ = from.elapsed_s;
  if (!from.swarm.is_null()) resume_state_ = std::move(from.swarm);
  for (std::size_t k = 0; k < stage_; ++k) iterations_before_ += experiment_.stages[k].swarm.stopping.max_iterations;
}

fs::path StagedRun::table_dir() const { return experiment_.output.table.parent_path(); }

std::size_t StagedRun::evaluations() const noexcept {
  std::size_t n = 0;
  for (const StageSummary& s : stages_done_) n += s.evaluations;
  return n;
}

std::size_t StagedRun::cache_hits() const noexcept {
  std::size_t n = 0;
  for (const StageSummary& s : stages_done_) n += s.cache_hits;
  return n;
}

double StagedRun::elapsed_s() const {
  return elapsed_before_s_ + std::chrono::duration<double>(Clock::now() - started_).count();
}

void StagedRun::start_stage() {
  const Stage& stage = experiment_.stages[stage_];
  const eval::Weights protected_weights = experiment_.evaluation ? experiment_.evaluation->weights : eval::Weights{};
  // Protected: the stage's own list of fields, or else the training and evaluation fields.
  if (stage.protect.fields) {
    objective_ = std::make_unique<StageObjective>(stage, table_, stage_worlds_[stage_], worlds_.get(*stage.protect.fields),
                                                  stage.weights, experiment_.threads, /*protect_training=*/false);
  } else {
    objective_ = std::make_unique<StageObjective>(stage, table_, stage_worlds_[stage_], protected_worlds_,
                                                  protected_weights, experiment_.threads);
  }
  if (options_.distributor) objective_->set_distributor(options_.distributor);
  StageObjective* objective = objective_.get();
  pso::Problem problem = stage_problem(stage, [objective](const Eigen::Ref<const Eigen::MatrixXd>& x,
                                                              Eigen::Ref<Eigen::VectorXd> f) { (*objective)(x, f); });
  const pso::Options options = swarm_options(stage, table_);
  if (resume_state_) {
    swarm_.emplace(pso::Swarm::from_state(std::move(problem), options, *resume_state_));
    resume_state_.reset();
  } else {
    swarm_.emplace(std::move(problem), options);
  }
  stage_evaluations_at_start_ = swarm_->evaluations();
}

const StepReport& StagedRun::step() {
  if (done_) throw std::logic_error("StagedRun::step: the run has ended");
  if (!swarm_) start_stage();
  const Stage& stage = experiment_.stages[stage_];
  const pso::IterationRecord& record = swarm_->step();
  log_ += log_row(stage_, stage.coding.label(), record);
  report_.stage = stage_;
  report_.stage_count = experiment_.stages.size();
  report_.bbcs = stage.coding.label();
  report_.record = record;
  report_.stage_iterations = stage.swarm.stopping.max_iterations;
  report_.stage_evaluations = record.evaluations - stage_evaluations_at_start_;
  report_.iterations_done = iterations_before_ + record.iteration;
  report_.iterations_total = iterations_total_;
  report_.stage_finished = swarm_->done();
  if (report_.stage_finished) finish_stage();
  return report_;
}

void StagedRun::finish_stage() {
  const Stage& stage = experiment_.stages[stage_];
  const pso::Result result = swarm_->result();
  std::vector<int> codes(stage.coding.dimension());
  for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = static_cast<int>(result.best_position(static_cast<Eigen::Index>(i)));
  const cdb::BehaviourParams behaviours_before = table_.behaviours.value_or(cdb::BehaviourParams{});
  table_ = stage.coding.decode(table_, codes);
  std::vector<std::pair<std::string, double>> tuned;
  if (!stage.behaviours.empty()) {
    const std::vector<double> values(result.best_position.data() + codes.size(),
                                     result.best_position.data() + result.best_position.size());
    table_.behaviours = stage.behaviours.decode(behaviours_before, values);
    const std::vector<std::string> names = stage.behaviours.names();
    const std::vector<double> repaired = stage.behaviours.encode(*table_.behaviours);
    for (std::size_t k = 0; k < names.size(); ++k) tuned.emplace_back(names[k], repaired[k]);
  }
  const cdb::Controller controller(table_);
  const auto scores = eval::evaluate_table(stage_worlds_[stage_], controller, stage.weights,
                                           batch_options(stage, experiment_.threads));

  StageSummary s;
  s.stage = stage_;
  s.name = stage.name;
  s.file = relative_path(stage.file, table_dir());
  s.coding = stage.coding;
  for (const int bbc : stage.coding.bbcs()) s.rules.push_back(table_.bbcs[static_cast<std::size_t>(bbc)]);
  s.behaviours = std::move(tuned);
  s.seed = stage.seed;
  s.weights = stage.weights;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    s.fields.push_back({scores[i].field, relative_path(stage.fields[i], table_dir()), scores[i].terms.total});
  }
  s.terms = summed(scores);
  s.objective = result.best_fitness;
  s.base_objective = objective_->base_objective();
  s.evaluations = result.evaluations;
  s.cache_hits = result.cache_hits;
  s.iterations = result.records.size();
  s.stop_reason = result.stop_reason;
  stages_done_.push_back(std::move(s));

  iterations_before_ += stage.swarm.stopping.max_iterations;
  swarm_.reset();
  objective_.reset();
  ++stage_;
  if (stage_ == experiment_.stages.size()) finish_run();
}

void StagedRun::finish_run() {
  const Experiment& e = experiment_;
  nlohmann::json stages = nlohmann::json::array();
  for (const StageSummary& s : stages_done_) stages.push_back(to_json(s));
  nlohmann::json provenance = {{"tool", options_.tool},
                               {"tool_version", tool_version()},
                               {"git_commit", git_commit()},
                               {"experiment", relative_path(e.file, table_dir())},
                               {"experiment_hash", e.hash},
                               {"seed", e.stages.front().seed},
                               {"evaluations", evaluations()},
                               {"cache_hits", cache_hits()},
                               {"stages", stages}};
  if (e.stages.size() == 1) {
    provenance["fitness"] = stages[0]["fitness"];
    provenance["terms"] = stages[0]["terms"];
    provenance["weights"] = stages[0]["weights"];
  }
  if (e.evaluation) {
    const cdb::Controller controller(table_);
    const auto scores = eval::evaluate_table(protected_worlds_, controller, e.evaluation->weights,
                                             batch_options(e.stages.back(), e.threads));
    nlohmann::json fields = nlohmann::json::array();
    for (std::size_t i = 0; i < scores.size(); ++i) {
      fields.push_back({{"field", scores[i].field},
                        {"file", relative_path(e.evaluation->fields[i], table_dir())},
                        {"fitness", scores[i].terms.total}});
    }
    const eval::FitnessTerms terms = summed(scores);
    provenance["evaluation"] = {{"weights", weights_json(e.evaluation->weights)}, {"fields", fields}};
    provenance["fitness"] = terms.total;
    provenance["terms"] = {{"time", terms.time}, {"way", terms.way}, {"coll", terms.coll}, {"wall", terms.wall}};
    provenance["weights"] = weights_json(e.evaluation->weights);
  }
  result_ = table_;
  result_.name = e.name;
  result_.provenance = provenance;
  done_ = true;
}

bool StagedRun::run(const std::function<bool(const StepReport&)>& observer) {
  while (!done_ && !stop_requested()) {
    const StepReport& r = step();
    if (observer && !observer(r)) break;
  }
  return done_;
}

Checkpoint StagedRun::checkpoint() const {
  if (done_) throw std::logic_error("StagedRun::checkpoint: the run has ended; its result() is the table");
  Checkpoint c;
  c.stage = stage_;
  if (swarm_) {
    c.swarm = swarm_->state_json();
  } else if (resume_state_) {
    c.swarm = *resume_state_;
  }
  c.table = table_;
  c.stages_done = stages_done_;
  c.log = log_;
  c.elapsed_s = elapsed_s();
  return c;
}

const cdb::RuleTable& StagedRun::result() const {
  if (!done_) throw std::logic_error("StagedRun::result: the run has not ended (step() until done())");
  return result_;
}

}  // namespace psfc::run
