#include "local_search.hpp"

namespace psfc::pso::detail {

LocalSearch::LocalSearch(const Problem& problem, std::size_t stall_after) : stall_after_(stall_after) {
  std::size_t count = 0;
  if (stall_after > 0)
    for (const Variable& v : problem.variables)
      if (v.kind == VariableKind::integer) count += static_cast<std::size_t>(v.upper - v.lower);
  neighbours_.resize(static_cast<Eigen::Index>(count), static_cast<Eigen::Index>(problem.dimension()));
  fitness_.resize(static_cast<Eigen::Index>(count));
  evaluated_.assign(count, 0);
}

std::ptrdiff_t LocalSearch::search(const Problem& problem, BatchEvaluation& evaluation, const Eigen::VectorXd& best,
                                   double best_fitness) {
  std::size_t m = 0;
  for (std::size_t d = 0; d < problem.dimension(); ++d) {
    if (problem.variables[d].kind != VariableKind::integer) continue;  // continuous: kept as the best's
    const double lo = problem.variables[d].lower, hi = problem.variables[d].upper;
    for (double value = lo; value <= hi; value += 1.0) {
      if (value == best(static_cast<Eigen::Index>(d))) continue;
      neighbours_.row(static_cast<Eigen::Index>(m)) = best.transpose();
      neighbours_(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(d)) = value;
      ++m;
    }
  }
  evaluation.evaluate(problem.fitness, neighbours_, m, fitness_, evaluated_);
  std::ptrdiff_t winner = -1;
  for (std::size_t r = 0; r < m; ++r)
    if (evaluated_[r] && fitness_(static_cast<Eigen::Index>(r)) < best_fitness &&
        (winner < 0 || fitness_(static_cast<Eigen::Index>(r)) < fitness_(winner)))
      winner = static_cast<std::ptrdiff_t>(r);
  descending_ = winner >= 0;
  best_polished_ = winner < 0;
  return winner;
}

void LocalSearch::write_state(nlohmann::json& state) const {
  if (enabled()) state["local_search"] = {{"descending", descending_}, {"best_polished", best_polished_}};
}

void LocalSearch::read_state(const StateReader& in, const nlohmann::json& state) {
  if (!enabled()) return;
  const nlohmann::json& local = in.member(state, "", "local_search");
  descending_ = in.boolean(in.member(local, "/local_search", "descending"), "/local_search/descending");
  best_polished_ = in.boolean(in.member(local, "/local_search", "best_polished"), "/local_search/best_polished");
}

}  // namespace psfc::pso::detail
