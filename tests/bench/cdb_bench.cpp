// bench-cdb: cost of one controller step (context inputs, bbc, weights, behaviours, fusion).
//   libcdb:    Controller::command / Controller::step
//   fuzzylite: the same behaviours as fuzzylite 6.0 engines (imported from libcdb's FLL export),
//              the context-weight part and the fusion in plain C++ (libcdb's own functions).
// Percepts: recorded along SFCR drives through toy rooms (every bbc occurs) plus random ones.
// Run: bench-cdb [--benchmark_repetitions=5]; the counter "per_step" is the time per step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <fl/Headers.h>

#include "psfc/cdb/cdb.hpp"
#include "toy_world.hpp"
#include "random_percept.hpp"

using namespace psfc::cdb;

namespace {

std::vector<Percept> make_percepts() {
  std::vector<Percept> out;
  const Controller controller(sfcr());
  const std::vector<std::vector<toy::Segment>> rooms = {
      {},
      {{1, 4.25, 8, 4.25}, {1, 5.75, 8, 5.75}},
      {{5, 4, 5, 6}},
      {{2, 6, 8, 6}},
      {{1.75, 0, 1.75, 3.5}, {3.25, 0, 3.25, 3.5}, {2.5, 4.25, 3.5, 4.25}}};
  const std::vector<std::array<double, 5>> runs = {
      {2, 2, 0, 8, 7}, {1.5, 4.7, 0.3, 9, 5}, {2, 5, 0, 8, 5}, {5, 4, 1.57, 5, 8}, {2.5, 1.25, 1.57, 3, 4.75}};
  for (std::size_t r = 0; r < rooms.size(); ++r) {
    toy::World world{{{0, 0, 10, 0}, {10, 0, 10, 10}, {10, 10, 0, 10}, {0, 10, 0, 0}}};
    for (const auto& s : rooms[r]) world.walls.push_back(s);
    toy::Pose pose{runs[r][0], runs[r][1], runs[r][2]};
    for (int step = 0; step < 600; ++step) {
      const Percept p = world.percept(pose, runs[r][3], runs[r][4]);
      out.push_back(p);
      const Command c = controller.command(p);
      const toy::Pose next = toy::advance(pose, c.v_mps, c.omega_radps);
      if (world.clearance(next) >= 0) pose = next;
    }
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> near(0.1, 1.5), any(0.1, 5.0);
  std::bernoulli_distribution pick(0.5);
  for (int i = 0; i < 1000; ++i)
    out.push_back(psfc::test::random_percept(rng, [&](auto& g) { return pick(g) ? near(g) : any(g); }, {0, 10, 3.14}));
  return out;
}

const std::vector<Percept>& percepts() {
  static const std::vector<Percept> p = make_percepts();
  return p;
}

// The same controller with fuzzylite engines for the behaviours.
class FuzzyliteController {
 public:
  explicit FuzzyliteController(RuleTable table, BehaviourParams params = {}) : table_(std::move(table)) {
    for (int b = 0; b < kBehaviourCount; ++b) {
      engines_[b].reset(fl::FllImporter().fromString(to_fll(params, static_cast<Behaviour>(b))));
      x_[b] = engines_[b]->getInputVariable(0);
      y_[b] = engines_[b]->getInputVariable(1);
      v_[b] = engines_[b]->getOutputVariable("v");
      omega_[b] = engines_[b]->getOutputVariable("omega");
    }
  }
  Command command(const Percept& percept) {
    const ContextInputs x = context_inputs(percept);
    const auto mu = context_memberships(x, table_.memberships);
    const int bbc = bbc_of(mu, table_.bbc_threshold);
    std::array<double, kBehaviourCount> weights{};
    for (int b = 0; b < kBehaviourCount; ++b) {
      weights[b] = is_active(bbc, static_cast<Behaviour>(b)) ? rule_weight(table_.bbcs[bbc].codes[b], mu, table_.t_norm) : 0.0;
    }
    const BehaviourInputs in = behaviour_inputs(percept, x);
    const std::array<std::pair<double, double>, kBehaviourCount> args = {
        std::pair{in.front_distance_m, in.front_balance_m}, std::pair{in.left_distance_m, in.left_wall_angle_m},
        std::pair{in.right_distance_m, in.right_wall_angle_m}, std::pair{in.goal_distance_m, in.goal_bearing_rad}};
    std::array<Command, kBehaviourCount> commands{};
    for (int b = 0; b < kBehaviourCount; ++b) {
      if (!(weights[b] > 0.0)) continue;
      x_[b]->setValue(args[b].first);
      y_[b]->setValue(args[b].second);
      engines_[b]->process();
      commands[b] = {v_[b]->getValue(), omega_[b]->getValue()};
    }
    return fuse(weights, commands).command;
  }

 private:
  RuleTable table_;
  std::array<std::unique_ptr<fl::Engine>, kBehaviourCount> engines_;
  std::array<fl::InputVariable*, kBehaviourCount> x_{};
  std::array<fl::InputVariable*, kBehaviourCount> y_{};
  std::array<fl::OutputVariable*, kBehaviourCount> v_{};
  std::array<fl::OutputVariable*, kBehaviourCount> omega_{};
};

void per_step(benchmark::State& state) {
  state.counters["per_step"] = benchmark::Counter(static_cast<double>(percepts().size()),
                                                  benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

void BM_cdb_command(benchmark::State& state) {
  const Controller controller(sfcr());
  for (auto _ : state) {
    for (const Percept& p : percepts()) benchmark::DoNotOptimize(controller.command(p));
  }
  per_step(state);
}
BENCHMARK(BM_cdb_command);

void BM_cdb_summary(benchmark::State& state) {
  const Controller controller(sfcr());
  for (auto _ : state) {
    for (const Percept& p : percepts()) benchmark::DoNotOptimize(controller.summary(p));
  }
  per_step(state);
}
BENCHMARK(BM_cdb_summary);

void BM_cdb_step_trace(benchmark::State& state) {
  const Controller controller(sfcr());
  for (auto _ : state) {
    for (const Percept& p : percepts()) benchmark::DoNotOptimize(controller.step(p));
  }
  per_step(state);
}
BENCHMARK(BM_cdb_step_trace);

void BM_fuzzylite_command(benchmark::State& state) {
  FuzzyliteController controller(sfcr());
  for (auto _ : state) {
    for (const Percept& p : percepts()) benchmark::DoNotOptimize(controller.command(p));
  }
  per_step(state);
}
BENCHMARK(BM_fuzzylite_command);

}  // namespace

int main(int argc, char** argv) {
  fl::fuzzylite::setMachEps(0.0);
  // Same commands from both, before timing anything.
  const Controller cdb(sfcr());
  FuzzyliteController fz(sfcr());
  double worst = 0.0;
  std::array<int, kBbcCount> bbcs{};
  for (const Percept& p : percepts()) {
    const Command a = cdb.command(p);
    const Command b = fz.command(p);
    worst = std::max({worst, std::abs(a.v_mps - b.v_mps), std::abs(a.omega_radps - b.omega_radps)});
    ++bbcs[cdb.step(p).bbc];
  }
  std::printf("percepts: %zu (per bbc:", percepts().size());
  for (int n : bbcs) std::printf(" %d", n);
  std::printf("); largest |libcdb - fuzzylite| = %.3g\n", worst);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
