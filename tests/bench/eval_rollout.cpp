// Google Benchmarks of whole rollouts: SFCR on each shipped field (ns per simulated step as a
// counter), and one batch evaluation. Not run by ctest; psfc-bench is the summary tool.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "psfc/cdb/rule_codes.hpp"
#include "psfc/eval/batch.hpp"

using namespace psfc;

namespace {

std::shared_ptr<const eval::World> shipped(int i) {
  const std::string name = (i < 10 ? "field0" : "field") + std::to_string(i) + ".json";
  return std::make_shared<const eval::World>(eval::load_world(std::string(PSFC_FIELDS_DIR) + "/" + name));
}

void BM_RolloutSfcr(benchmark::State& state) {
  const auto world = shipped(static_cast<int>(state.range(0)));
  const cdb::Controller sfcr(cdb::sfcr());
  long long steps = 0;
  for (auto _ : state) {
    const eval::RolloutOutcome out = eval::rollout(*world, sfcr);
    benchmark::DoNotOptimize(out.final_pose.x_m);
    steps += out.steps - out.fast_forward_steps;
  }
  state.counters["step_ns"] = benchmark::Counter(static_cast<double>(steps) * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RolloutSfcr)->DenseRange(1, 15)->Unit(benchmark::kMicrosecond);

void BM_BatchBbc7(benchmark::State& state) {
  std::vector<std::shared_ptr<const eval::World>> worlds;
  for (int i = 1; i <= 15; ++i) worlds.push_back(shipped(i));
  eval::BatchOptions options;
  options.threads = static_cast<int>(state.range(0));
  const eval::BatchEvaluator evaluator(worlds, cdb::sfcr(), 7, {}, options);
  const std::vector<int> codes = cdb::particle_from_bbc_rules(7, cdb::sfcr().bbcs[7]);
  Eigen::MatrixXd particles(16, static_cast<Eigen::Index>(codes.size()));
  for (Eigen::Index r = 0; r < particles.rows(); ++r) {
    for (Eigen::Index c = 0; c < particles.cols(); ++c) particles(r, c) = codes[static_cast<std::size_t>(c)];
  }
  Eigen::VectorXd fitness(particles.rows());
  for (auto _ : state) {
    evaluator(particles, fitness);
    benchmark::DoNotOptimize(fitness.data());
  }
}
BENCHMARK(BM_BatchBbc7)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
