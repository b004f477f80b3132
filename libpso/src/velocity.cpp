// The velocity rules' parameters: their coefficients, the inertia weights of the schedules
// (SPEC §5), the first velocities, the coefficient lanes' seeds and state. The move itself is
// in velocity_move.cpp.
#include "velocity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace psfc::pso::detail {
namespace {

constexpr double kConstrictionChi = 0.7298;  // Clerc & Kennedy 2002, SPEC §5
const double kSpsoInertia = 1.0 / (2.0 * std::numbers::ln2);  // SPSO-2011, SPEC §5
const double kSpsoAcceleration = 0.5 + std::numbers::ln2;      // SPSO-2011, SPEC §5
constexpr double kClpsoAcceleration = 1.49445;  // Liang et al. 2006, CLPSO's c
constexpr double kClpsoSocial = 1.0;  // libpso's social term on CLPSO, chosen by measurement

}  // namespace

VelocityUpdate::VelocityUpdate(const Options& options, std::size_t dimension)
    : rule_(options.velocity),
      bounds_(options.bounds),
      schedule_(options.inertia),
      inertia_start_(options.inertia_start),
      inertia_end_(options.inertia_end),
      sigmoid_n_(options.sigmoid_n),
      offset_(static_cast<Eigen::Index>(dimension)),
      direction_(static_cast<Eigen::Index>(dimension)) {
  switch (rule_) {
    case VelocityRule::inertia:
      cognitive_ = options.cognitive.value_or(2.0);
      social_ = options.social.value_or(2.0);
      break;
    case VelocityRule::constriction:
      cognitive_ = options.cognitive.value_or(2.05);
      social_ = options.social.value_or(2.05);
      break;
    case VelocityRule::spso2011:
      cognitive_ = options.cognitive.value_or(kSpsoAcceleration);
      social_ = options.social.value_or(kSpsoAcceleration);
      break;
    case VelocityRule::comprehensive_learning:
      cognitive_ = options.cognitive.value_or(kClpsoAcceleration);
      social_ = options.social.value_or(kClpsoSocial);
      break;
  }
  const auto& stop = options.stopping;
  const std::size_t size = options.swarm_size;
  if (stop.max_iterations > 0)
    horizon_ = stop.max_iterations;
  else if (stop.max_evaluations > 0)
    horizon_ = (stop.max_evaluations + size - 1) / size;
  if (rule_ == VelocityRule::inertia && schedule_ != InertiaSchedule::constant && horizon_ == 0)
    throw std::invalid_argument(
        "pso::Options: the linear and sigmoid inertia schedules need stopping.max_iterations or "
        "stopping.max_evaluations (they define the horizon K)");
}

void VelocityUpdate::seed_lanes(Random& random) noexcept {
  // A zero lane would stay zero; for a 256-bit random state that has probability 2^-256, but it
  // costs one test.
  for (auto& word : coefficient_words_) word = random.next();
  for (std::size_t lane = 0; lane < 2; ++lane)
    if ((coefficient_words_[4 * lane] | coefficient_words_[4 * lane + 1] | coefficient_words_[4 * lane + 2] |
         coefficient_words_[4 * lane + 3]) == 0)
      coefficient_words_[4 * lane] = 1;
}

void VelocityUpdate::initialise(Particles& particles, const SearchBox& box, Random& random) const {
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (std::size_t d = 0; d < particles.dimension(); ++d) {
      const double x = particles.positions(i, d);
      // SPSO-2011 draws v in [lower − x, upper − x]; the classic rules half of a random
      // difference, so that the first move stays inside the box.
      const double v = rule_ == VelocityRule::spso2011 ? random.uniform(box.lower(d) - x, box.upper(d) - x)
                                                       : 0.5 * (random.uniform(box.lower(d), box.upper(d)) - x);
      particles.velocities(i, d) = std::clamp(v, -box.velocity_limit(d), box.velocity_limit(d));
    }
}

double VelocityUpdate::inertia_weight(std::size_t k) const noexcept {
  const double ws = inertia_start_, we = inertia_end_;
  const double big_k = static_cast<double>(horizon_);
  switch (schedule_) {
    case InertiaSchedule::constant:
      return ws;
    case InertiaSchedule::linear:
      return ws - (ws - we) * std::min(1.0, static_cast<double>(k) / big_k);
    case InertiaSchedule::sigmoid: {
      // SDIW (SPEC §5): u = 10^(log10 K − 2); exp overflowing to inf gives w = we, not NaN.
      const double u = std::pow(10.0, std::log10(big_k) - 2.0);
      return (ws - we) / (1.0 + std::exp(u * (static_cast<double>(k) - sigmoid_n_ * big_k))) + we;
    }
  }
  return ws;
}

double VelocityUpdate::weight(std::size_t k) const noexcept {
  switch (rule_) {
    case VelocityRule::inertia: return inertia_weight(k);
    case VelocityRule::constriction: return kConstrictionChi;
    case VelocityRule::spso2011: return kSpsoInertia;
    case VelocityRule::comprehensive_learning: {
      // CLPSO's linear 0.9 → 0.4 over the horizon; no horizon: the constriction factor, stable.
      const double ws = inertia_start_, we = inertia_end_;
      return horizon_ > 0 ? ws - (ws - we) * std::min(1.0, static_cast<double>(k) / static_cast<double>(horizon_))
                          : kConstrictionChi;
    }
  }
  return 0.0;
}

void VelocityUpdate::write_state(nlohmann::json& state) const {
  state["inertia_horizon"] = horizon_;
  state["coefficient_random"] = {{"words", nlohmann::json(coefficient_words_)}};
}

void VelocityUpdate::read_state(const StateReader& in, const nlohmann::json& state) {
  horizon_ = in.count(in.member(state, "", "inertia_horizon"), "/inertia_horizon");
  const nlohmann::json& lanes = in.member(state, "", "coefficient_random");
  const nlohmann::json& words =
      in.array(in.member(lanes, "/coefficient_random", "words"), "/coefficient_random/words", coefficient_words_.size());
  for (std::size_t k = 0; k < coefficient_words_.size(); ++k)
    coefficient_words_[k] = in.count(words[k], "/coefficient_random/words/" + std::to_string(k));
  for (std::size_t lane = 0; lane < 2; ++lane) {
    const auto* w = coefficient_words_.data() + 4 * lane;
    if ((w[0] | w[1] | w[2] | w[3]) == 0)
      in.fail("/coefficient_random/words", "expected no lane (words 4k to 4k + 3) all zero");
  }
}

}  // namespace psfc::pso::detail
