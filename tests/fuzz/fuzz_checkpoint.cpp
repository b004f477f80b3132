// libFuzzer target: the checkpoint loader of psfc-optimize --resume, against the small experiment
// tests/fuzz/checkpoint-experiment/staged.json (loaded once). For each input, as a resumed
// run::StagedRun does: run::checkpoint_from_json, the finished stages' summaries, then, when the
// checkpoint holds a swarm, pso::Swarm::from_state on the stage's problem and options (the
// checkpoint's table as base), and the resumed swarm steps to its end. The expected rejection,
// from the loader and from from_state alike: io::InputError.
//
// The stage's fitness here is a cheap stand-in (the sum of the codes), not the rollouts of
// StageObjective: from_state and step do not depend on what the fitness computes, and rollouts
// would cut the executions per second a hundredfold.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "psfc/run/checkpoint.hpp"
#include "psfc/run/stage_objective.hpp"
#include "fuzz_guard.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/pso/pso.hpp"

namespace {
std::optional<psfc::run::Experiment> g_experiment;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_experiment = psfc::run::load_experiment(PSFC_SOURCE_DIR "/tests/fuzz/checkpoint-experiment/staged.json");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psfc;
  const run::Experiment& e = *g_experiment;
  return fuzz::run_guarded([&] {
    const nlohmann::json doc = io::parse_json_text(fuzz::as_text(data, size), "fuzz-checkpoint.json");
    const run::Checkpoint checkpoint = run::checkpoint_from_json(doc, "fuzz-checkpoint.json", e);
    // A resumed run writes every finished stage's summary back into its provenance.
    for (const run::StageSummary& s : checkpoint.stages_done) (void)run::to_json(s);
    if (checkpoint.swarm.is_null()) return;
    const run::Stage& stage = e.stages[checkpoint.stage];
    pso::Problem problem = run::stage_problem(
        stage.bbc, [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) { f = x.rowwise().sum(); });
    const pso::Options options = run::swarm_options(stage, checkpoint.table);
    pso::Swarm swarm = pso::Swarm::from_state(problem, options, checkpoint.swarm, "fuzz-checkpoint.json", "/swarm");
    while (!swarm.done()) swarm.step();
  });
}
