// libFuzzer target: the checkpoint loader of psfc-optimize --resume, against the small experiment
// tests/fuzz/checkpoint-experiment/staged.json (loaded once). For each input, as psfc_optimize.cpp does:
// tools::checkpoint_from_json, the totals over the finished stages' summaries, then, when the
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

#include "checkpoint.hpp"
#include "fuzz_guard.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/pso/pso.hpp"

namespace {
std::optional<psfc::eval::Experiment> g_experiment;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_experiment = psfc::eval::load_experiment(PSFC_SOURCE_DIR "/tests/fuzz/checkpoint-experiment/staged.json");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psfc;
  const eval::Experiment& e = *g_experiment;
  return fuzz::run_guarded([&] {
    const nlohmann::json doc = io::parse_json_text(fuzz::as_text(data, size), "fuzz-checkpoint.json");
    const tools::Checkpoint checkpoint = tools::checkpoint_from_json(doc, "fuzz-checkpoint.json", e);
    // psfc_optimize.cpp reads these counters from every finished stage.
    std::size_t evaluations = 0, cache_hits = 0;
    for (const auto& s : checkpoint.stages_done) {
      evaluations += s.at("evaluations").get<std::size_t>();
      cache_hits += s.at("cache_hits").get<std::size_t>();
    }
    (void)evaluations;
    (void)cache_hits;
    if (checkpoint.swarm.is_null()) return;
    const eval::Stage& stage = e.stages[checkpoint.stage];
    pso::Problem problem = pso::Problem::integer(
        static_cast<std::size_t>(cdb::particle_length(stage.bbc)), -1, 1,
        [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) { f = x.rowwise().sum(); });
    const pso::Options options = eval::swarm_options(stage, checkpoint.table);
    pso::Swarm swarm = pso::Swarm::from_state(problem, options, checkpoint.swarm, "fuzz-checkpoint.json", "/swarm");
    while (!swarm.done()) swarm.step();
  });
}
