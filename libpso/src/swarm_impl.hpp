#pragma once
// pso::Swarm's implementation: the parts of a swarm, one concept each (src/*.hpp), and the
// iteration that ties them together (swarm.cpp); their state JSON (state.cpp).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "evaluation.hpp"
#include "learning.hpp"
#include "local_search.hpp"
#include "particles.hpp"
#include "psfc/pso/swarm.hpp"
#include "search_box.hpp"
#include "stopping.hpp"
#include "topology.hpp"
#include "velocity.hpp"

namespace psfc::pso {

class Swarm::Impl {
 public:
  Impl(Problem problem, Options options);

  const IterationRecord& step();
  Result run(const Observer& observer);
  Result result() const;

  nlohmann::json state_json() const;
  /// Overwrites the state of this swarm (built from the same problem and options) with `state`.
  void read_state(const nlohmann::json& state, const std::string& file, const std::string& pointer);

  bool done() const noexcept { return stop_.done(); }
  StopReason stop_reason() const noexcept { return stop_.reason(); }
  const Best& best() const noexcept { return best_; }
  const std::vector<IterationRecord>& records() const noexcept { return records_; }
  std::size_t iteration() const noexcept { return iteration_; }
  std::size_t evaluations() const noexcept { return evaluation_.evaluations(); }
  std::size_t cache_hits() const noexcept { return evaluation_.cache_hits(); }
  const Problem& problem() const noexcept { return problem_; }
  const Options& options() const noexcept { return options_; }

 private:
  double move_particles();  // returns the inertia weight used
  void evaluate_particles();
  void update_bests();
  void local_search_step();
  IterationRecord record(bool local_search, double inertia) noexcept;

  Problem problem_;
  Options options_;
  Random random_;  // positions, velocities, links, exemplars, normals, bound redraws, mutations
  detail::SearchBox box_;
  detail::Particles particles_;
  detail::VelocityUpdate velocity_;
  detail::InformantLinks links_;
  std::optional<detail::Exemplars> exemplars_;  // comprehensive_learning only
  detail::BatchEvaluation evaluation_;
  detail::LocalSearch local_search_;
  detail::StopCheck stop_;
  Eigen::VectorXd centroid_;  // scratch of the diversity

  Best best_;
  Eigen::VectorXd best_internal_;  // the best in internal coordinates
  std::size_t iteration_ = 0;
  std::size_t stall_ = 0;  // iterations in a row without a better best
  std::vector<IterationRecord> records_;
};

}  // namespace psfc::pso
