// One synchronous iteration: move every particle (or search the best's neighbourhood), score
// the batch, update the bests and the links, record, check the stopping criteria. The parts
// are in their own files (swarm_impl.hpp lists them); Swarm forwards to its Impl.
#include "swarm_impl.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "diversity.hpp"
#include "mutation.hpp"
#include "options_check.hpp"

namespace psfc::pso {

Swarm::Impl::Impl(Problem problem, Options options)
    : problem_(std::move(problem)), options_(std::move(options)), random_(options_.seed) {
  problem_.validate();
  detail::check_options(problem_, options_);
  const std::size_t size = options_.swarm_size, dimension = problem_.dimension();
  box_ = detail::SearchBox(problem_, options_.velocity_clamp);
  velocity_ = detail::VelocityUpdate(options_, dimension);
  particles_ = detail::Particles(size, dimension);
  local_search_ = detail::LocalSearch(problem_, options_.local_search_stall);
  evaluation_ = detail::BatchEvaluation(problem_, options_, std::max(size, local_search_.neighbour_count()));
  if (options_.velocity == VelocityRule::comprehensive_learning)
    exemplars_.emplace(size, dimension, options_.learning_probability_min, options_.learning_probability_max,
                       options_.refresh_gap);
  centroid_.resize(static_cast<Eigen::Index>(dimension));
  best_.position = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dimension));
  best_.fitness = std::numeric_limits<double>::infinity();
  best_internal_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dimension));
  if (velocity_.horizon() > 0) records_.reserve(velocity_.horizon() + 1);  // no growth inside a run

  // The draws in a fixed order, which keeps the seed meaningful: the coefficient lanes, the
  // positions (given ones first), the velocities, the links.
  velocity_.seed_lanes(random_);
  particles_.place(box_, options_.initial_positions, random_);
  velocity_.initialise(particles_, box_, random_);
  links_ = detail::InformantLinks(options_.topology, options_.informants, size, random_);
  stop_ = detail::StopCheck(options_.stopping);
}

double Swarm::Impl::move_particles() {
  links_.compute_local_bests(particles_.personal_best_fitness);
  const double w = velocity_.weight(iteration_ - 2);  // moves done before this one: iteration − 2
  velocity_.move(particles_, box_, links_.local_best(), exemplars_ ? &*exemplars_ : nullptr, iteration_ == 2, w,
                 random_);
  if (options_.mutation_probability > 0.0)
    detail::mutate_integer_coordinates(particles_, problem_, box_, options_.mutation_probability,
                                       options_.mutation_centre, random_);
  return w;
}

void Swarm::Impl::evaluate_particles() {
  // Continuous columns as they are; after the first iteration the move has written them.
  Eigen::MatrixXd& decoded = particles_.decoded;
  if (iteration_ == 1) decoded = particles_.positions;
  const std::size_t size = particles_.size();
  for (std::size_t d = 0; d < problem_.dimension(); ++d) {
    if (!box_.is_integer[d]) continue;
    const double lo = problem_.variables[d].lower, hi = problem_.variables[d].upper;
    double* column = decoded.col(static_cast<Eigen::Index>(d)).data();
    for (std::size_t i = 0; i < size; ++i) column[i] = detail::decode_integer(column[i], lo, hi);
  }
  evaluation_.evaluate(problem_.fitness, decoded, size, particles_.fitness, particles_.evaluated);
}

void Swarm::Impl::update_bests() {
  detail::Particles& p = particles_;
  bool improved = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.evaluated[i]) continue;
    const auto row = static_cast<Eigen::Index>(i);
    if (p.fitness(row) < p.personal_best_fitness(row)) {
      p.personal_best_fitness(row) = p.fitness(row);
      p.personal_best.row(row) = p.positions.row(row);
      if (exemplars_) exemplars_->personal_best_improved(i);
    } else if (exemplars_) {
      exemplars_->personal_best_stalled(i);
    }
    if (p.fitness(row) < best_.fitness) {
      best_.fitness = p.fitness(row);
      best_.position = p.decoded.row(row).transpose();
      best_internal_ = p.positions.row(row).transpose();
      improved = true;
    }
  }
  stall_ = improved ? 0 : stall_ + 1;
  if (improved) local_search_.best_improved();
  links_.after_iteration(improved, random_);
}

// The particles do not move; the improvement reaches them through the personal best of the
// particle that held the best, so the topology spreads it as any other.
void Swarm::Impl::local_search_step() {
  const std::ptrdiff_t winner = local_search_.search(problem_, evaluation_, best_.position, best_.fitness);
  if (winner < 0) {
    ++stall_;
    return;
  }
  detail::Particles& p = particles_;
  Eigen::Index owner = 0;  // the first particle with the lowest personal-best fitness
  for (Eigen::Index i = 1; i < static_cast<Eigen::Index>(p.size()); ++i)
    if (p.personal_best_fitness(i) < p.personal_best_fitness(owner)) owner = i;
  best_.fitness = local_search_.fitness()(winner);
  best_.position = local_search_.neighbours().row(winner).transpose();
  best_internal_ = best_.position;  // integer coordinates: the value is the centre of its basin
  p.personal_best.row(owner) = local_search_.neighbours().row(winner);
  p.personal_best_fitness(owner) = best_.fitness;
  if (exemplars_) exemplars_->personal_best_improved(static_cast<std::size_t>(owner));
  stall_ = 0;
}

IterationRecord Swarm::Impl::record(bool local_search, double inertia) noexcept {
  IterationRecord r;
  r.iteration = iteration_;
  r.evaluations = evaluation_.evaluations();
  r.cache_hits = evaluation_.cache_hits();
  r.best = best_.fitness;
  double sum = 0.0;
  std::size_t count = 0;
  const Eigen::VectorXd& fitness = local_search ? local_search_.fitness() : particles_.fitness;
  const std::vector<char>& evaluated = local_search ? local_search_.evaluated() : particles_.evaluated;
  for (std::size_t i = 0; i < evaluated.size(); ++i)
    if (evaluated[i]) {
      sum += fitness(static_cast<Eigen::Index>(i));
      ++count;
    }
  r.mean = count > 0 ? sum / static_cast<double>(count) : 0.0;
  r.diversity = detail::diversity(particles_.positions, centroid_, box_.range_norm);
  r.inertia = inertia;
  r.elapsed_s = stop_.elapsed_s();
  return r;
}

const IterationRecord& Swarm::Impl::step() {
  if (done())
    throw std::logic_error("pso::Swarm::step: the run has ended (" + std::string(to_string(stop_reason())) + ")");
  ++iteration_;
  double inertia = 0.0;  // no move in the first iteration nor in a local search
  const bool local = local_search_.due(iteration_, stall_);
  if (local) {
    local_search_step();
  } else {
    if (iteration_ > 1) inertia = move_particles();
    evaluate_particles();
    update_bests();
  }
  records_.push_back(record(local, inertia));
  stop_.check({.best = best_.fitness,
               .evaluations = evaluation_.evaluations(),
               .space_exhausted = evaluation_.space_exhausted(),
               .iteration = iteration_,
               .stall = stall_,
               .elapsed_s = records_.back().elapsed_s});
  return records_.back();
}

Result Swarm::Impl::run(const Observer& observer) {
  stop_.require_an_end(evaluation_.cached(), static_cast<bool>(observer));
  while (!done()) {
    const IterationRecord& r = step();
    if (observer && !observer(r) && !done()) stop_.stop_by_callback();
  }
  return result();
}

Result Swarm::Impl::result() const {
  Result r;
  r.best_position = best_.position;
  r.best_fitness = best_.fitness;
  r.records = records_;
  r.stop_reason = stop_reason();
  r.evaluations = evaluations();
  r.cache_hits = cache_hits();
  return r;
}

// --- Swarm: the public value, forwarding to its Impl ------------------------------------------

Swarm::Swarm(Problem problem, Options options) : impl_(std::make_unique<Impl>(std::move(problem), std::move(options))) {}
Swarm::Swarm(const Swarm& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Swarm::Swarm(Swarm&&) noexcept = default;
Swarm& Swarm::operator=(const Swarm& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
Swarm& Swarm::operator=(Swarm&&) noexcept = default;
Swarm::~Swarm() = default;

Swarm Swarm::from_state(Problem problem, Options options, const nlohmann::json& state, const std::string& file,
                        const std::string& pointer) {
  Swarm swarm(std::move(problem), std::move(options));
  swarm.impl_->read_state(state, file, pointer);
  return swarm;
}

const IterationRecord& Swarm::step() { return impl_->step(); }
Result Swarm::run(const Observer& observer) { return impl_->run(observer); }
bool Swarm::done() const noexcept { return impl_->done(); }
StopReason Swarm::stop_reason() const noexcept { return impl_->stop_reason(); }
const Best& Swarm::best() const noexcept { return impl_->best(); }
Result Swarm::result() const { return impl_->result(); }
const std::vector<IterationRecord>& Swarm::records() const noexcept { return impl_->records(); }
std::size_t Swarm::iteration() const noexcept { return impl_->iteration(); }
std::size_t Swarm::evaluations() const noexcept { return impl_->evaluations(); }
std::size_t Swarm::cache_hits() const noexcept { return impl_->cache_hits(); }
const Problem& Swarm::problem() const noexcept { return impl_->problem(); }
const Options& Swarm::options() const noexcept { return impl_->options(); }
nlohmann::json Swarm::state_json() const { return impl_->state_json(); }

}  // namespace psfc::pso
