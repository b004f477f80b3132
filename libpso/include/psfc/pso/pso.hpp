#pragma once
// libpso: a generic particle swarm (SPEC §5). It knows nothing of robots.
//
//   #include <psfc/pso/pso.hpp>
//   namespace pso = psfc::pso;
//
//   auto problem = pso::Problem::box(10, -100.0, 100.0,
//       [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
//         f = x.rowwise().squaredNorm();          // one fitness per row (candidate), minimised
//       });
//   pso::Options options;                          // named fields, documented defaults
//   options.stopping.max_evaluations = 20000;
//   options.seed = 7;                              // same seed, same bits, any thread count
//   pso::Result result = pso::minimize(problem, options);
//   // result.best_position, result.best_fitness, result.records, to_string(result.stop_reason)
//
// Integer problems (e.g. codes in {-1, 0, 1}): pso::Problem::integer(20, -1, 1, fn); the
// batch function then sees exact integers and each distinct vector is evaluated once (the
// cache, pso::FitnessCache, which also serves any other batch scoring of integer vectors).
// To checkpoint: pso::Swarm swarm(problem, options); swarm.step(); ... swarm.state_json(), and
// later pso::Swarm::from_state(problem, options, json).run() continues bit for bit.
// Options as JSON (flat, keys named as the fields): pso::to_json(options) and
// pso::options_from_json(json, file, pointer); enum names: pso::to_string, pso::from_string.
// Ground truth for small integer spaces: pso::exhaustive_minimize(problem) scores every point in
// batches and returns the optimum, the first point reaching it and how many share it.

#include "psfc/pso/exhaustive.hpp"
#include "psfc/pso/fitness_cache.hpp"
#include "psfc/pso/names.hpp"
#include "psfc/pso/options.hpp"
#include "psfc/pso/options_json.hpp"
#include "psfc/pso/problem.hpp"
#include "psfc/pso/random.hpp"
#include "psfc/pso/record.hpp"
#include "psfc/pso/swarm.hpp"

namespace psfc::pso {

/// Runs a swarm from scratch to the end; `observer` sees every record and may stop the run.
inline Result minimize(Problem problem, Options options, const Observer& observer = {}) {
  Swarm swarm(std::move(problem), std::move(options));
  return swarm.run(observer);
}

}  // namespace psfc::pso
