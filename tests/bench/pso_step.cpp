// One swarm iteration (move + batch evaluation + bests + record) on a trivial 30-D objective,
// per velocity rule and topology: the bookkeeping cost that psfc-baseline reports per evaluation.
#include <benchmark/benchmark.h>

#include <psfc/pso/pso.hpp>

namespace pso = psfc::pso;

namespace {
void swarm_step(benchmark::State& state) {
  pso::Options options;
  options.velocity = static_cast<pso::VelocityRule>(state.range(0));
  options.topology = static_cast<pso::Topology>(state.range(1));
  options.swarm_size = 40;
  const auto trivial = [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    f = x.col(0);
  };
  pso::Swarm swarm(pso::Problem::box(30, -100.0, 100.0, trivial), options);
  for (int warm = 0; warm < 50; ++warm) swarm.step();
  for (auto _ : state) benchmark::DoNotOptimize(swarm.step().best);
  state.SetItemsProcessed(state.iterations() * 40);  // evaluations
  state.SetLabel(std::string(pso::to_string(options.velocity)) + "/" + std::string(pso::to_string(options.topology)));
}
}  // namespace

BENCHMARK(swarm_step)->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3}});
BENCHMARK_MAIN();
