// Uses the installed libraries as a program outside the tree would: solves two tiny problems
// with libpso, then writes a field and a two-stage experiment and runs it through psfc::run's
// staged run, checking the answers.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <psfc/cdb/rule_table.hpp>
#include <psfc/eval/field.hpp>
#include <psfc/io/json_reader.hpp>
#include <psfc/pso/pso.hpp>
#include <psfc/run/experiment.hpp>
#include <psfc/run/staged_run.hpp>

namespace pso = psfc::pso;
namespace fs = std::filesystem;

namespace {

// Two stages (bbc0 in free space, then bbc4 with a box ahead) on one field of the consumer's own.
bool staged_run_works() {
  const fs::path dir = fs::temp_directory_path() /
                       ("psfc-consumer-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(dir);
  std::ofstream(dir / "field.json") << R"({"name": "box", "obstacles": [[[4.5, 4.5], [5.5, 4.5], [5.5, 5.5], [4.5, 5.5]]],
      "start": [2, 5, 0], "targets": [[8, 5]], "time_limit_s": 40})";
  for (const int bbc : {0, 4}) {
    std::ofstream(dir / ("s" + std::to_string(bbc) + ".json"))
        << R"({"name": "s)" << bbc << R"(", "bbc": )" << bbc << R"(, "fields": ["field.json"],
        "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "swarm": {"swarm_size": 4, "max_iterations": 3},
        "output": {"table": "unused.json", "log": "unused.csv"}})";
  }
  std::ofstream(dir / "staged.json") << R"({"name": "consumer", "stages": ["s0.json", "s4.json"], "seed": 2,
      "output": {"table": ")" << (dir / "table.json").string() << R"(", "log": "log.csv"}})";
  psfc::run::StagedRun run(psfc::run::load_experiment(dir / "staged.json"));
  std::size_t steps = 0;
  while (!run.done()) {
    run.step();
    ++steps;
  }
  const psfc::cdb::RuleTable& table = run.result();
  const bool ok = steps == 6 && run.stages_done().size() == 2 && table.provenance["stages"].size() == 2 &&
                  table.bbcs[4] == run.stages_done()[1].rules.at(0);
  std::cout << "psfc consumer: staged run " << (ok ? "ok" : "WRONG") << " (" << steps << " iterations, "
            << run.evaluations() << " evaluations)\n";
  fs::remove_all(dir);
  return ok;
}

}  // namespace

int main() {
  // Integer: the codes (1, -1, 0, 1, -1) under an L1 distance.
  const Eigen::VectorXd codes = (Eigen::VectorXd(5) << 1, -1, 0, 1, -1).finished();
  pso::Options options;
  options.seed = 3;
  options.stopping.max_iterations = 300;
  options.stopping.target_fitness = 0.0;
  const pso::Result integer = pso::minimize(
      pso::Problem::integer(5, -1, 1,
                            [&](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
                              for (Eigen::Index i = 0; i < x.rows(); ++i)
                                f(i) = (x.row(i).transpose() - codes).cwiseAbs().sum();
                            }),
      options);
  // Continuous: a 3-D sphere centred at (1, 2, 3).
  const Eigen::Vector3d centre(1, 2, 3);
  pso::Options continuous;
  continuous.stopping.max_evaluations = 6000;
  const pso::Result sphere = pso::minimize(
      pso::Problem::box(3, -5, 5,
                        [&](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
                          for (Eigen::Index i = 0; i < x.rows(); ++i)
                            f(i) = (x.row(i).transpose() - Eigen::VectorXd(centre)).squaredNorm();
                        }),
      continuous);
  const bool ok = integer.best_position == codes && (sphere.best_position - Eigen::VectorXd(centre)).norm() < 1e-4;
  std::cout << "psfc consumer: " << (ok ? "ok" : "WRONG") << " (integer " << pso::to_string(integer.stop_reason)
            << " after " << integer.evaluations << " evaluations, sphere error " << sphere.best_fitness << ")\n";
  return ok && staged_run_works() ? 0 : 1;
}
