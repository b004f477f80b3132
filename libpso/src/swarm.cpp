#include "psfc/pso/swarm.hpp"

#include "lane_random.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__AVX2__)
#define PSFC_PSO_AVX2_DISPATCH 1
#else
#define PSFC_PSO_AVX2_DISPATCH 0
#endif

namespace psfc::pso {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNegligibleVelocity = 1e-280;
constexpr double kConstrictionChi = 0.7298;  // Clerc & Kennedy 2002, SPEC §5
const double kSpsoInertia = 1.0 / (2.0 * std::numbers::ln2);  // SPSO-2011, SPEC §5
const double kSpsoAcceleration = 0.5 + std::numbers::ln2;      // SPSO-2011, SPEC §5
constexpr double kClpsoAcceleration = 1.49445;  // Liang et al. 2006, CLPSO's c
constexpr double kClpsoSocial = 1.0;  // libpso's social term on CLPSO, chosen by measurement

void check_options(const Problem& problem, const Options& o) {
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("pso::Options: " + what);
  };
  if (o.swarm_size < 1) bad("swarm_size must be at least 1");
  if (o.swarm_size > std::numeric_limits<std::uint32_t>::max()) bad("swarm_size must be below 2^32");
  if (o.topology == Topology::adaptive_random && o.informants < 1)
    bad("informants must be at least 1 for the adaptive random topology");
  if (!std::isfinite(o.inertia_start) || !std::isfinite(o.inertia_end) || !std::isfinite(o.sigmoid_n))
    bad("inertia_start, inertia_end and sigmoid_n must be finite");
  if ((o.cognitive && !std::isfinite(*o.cognitive)) || (o.social && !std::isfinite(*o.social)))
    bad("cognitive and social must be finite");
  if (std::isnan(o.velocity_clamp)) bad("velocity_clamp must be a number");
  if (o.velocity == VelocityRule::comprehensive_learning) {
    if (o.refresh_gap < 1) bad("refresh_gap must be at least 1");
    if (!(o.learning_probability_min >= 0.0 && o.learning_probability_min <= 1.0) ||
        !(o.learning_probability_max >= 0.0 && o.learning_probability_max <= 1.0))
      bad("learning_probability_min and learning_probability_max must be in [0, 1]");
  }
  if (!(o.mutation_probability >= 0.0 && o.mutation_probability <= 1.0))
    bad("mutation_probability must be in [0, 1]");
  if (o.local_search_stall > 0 && !problem.all_integer())
    bad("local_search_stall needs an all-integer problem (it searches one-coordinate changes)");
  if (std::isnan(o.stopping.target_fitness)) bad("stopping.target_fitness must not be NaN");
  if (!(o.stopping.wall_time_s >= 0.0)) bad("stopping.wall_time_s must be >= 0");
  if (o.initial_positions.size() > o.swarm_size)
    bad("more initial_positions (" + std::to_string(o.initial_positions.size()) +
        ") than swarm_size (" + std::to_string(o.swarm_size) + ")");
  for (std::size_t i = 0; i < o.initial_positions.size(); ++i) {
    const auto& x = o.initial_positions[i];
    const std::string where = "initial_positions[" + std::to_string(i) + "]";
    if (x.size() != problem.dimension())
      bad(where + " has " + std::to_string(x.size()) + " values, expected " +
          std::to_string(problem.dimension()));
    for (std::size_t d = 0; d < x.size(); ++d) {
      const auto& v = problem.variables[d];
      if (!(x[d] >= v.lower && x[d] <= v.upper))
        bad(where + "[" + std::to_string(d) + "] = " + std::to_string(x[d]) + " is outside [" +
            std::to_string(v.lower) + ", " + std::to_string(v.upper) + "]");
      if (v.kind == VariableKind::integer && std::floor(x[d]) != x[d])
        bad(where + "[" + std::to_string(d) + "] must be an integer");
    }
  }
}

// Decoding of an integer coordinate (SPEC §5): basin [k − 0.5, k + 0.5) for every k, the top
// bound upper + 0.5 itself belongs to `upper`, so every integer has a basin of width 1 and the
// decoded value never leaves [lower, upper].
double decode_integer(double x, double lower, double upper) noexcept {
  return std::clamp(std::floor(x + 0.5), lower, upper);
}

// The velocity clamped to ±limit, written as selects so that the loops using it vectorise. A
// converged swarm's velocities decay geometrically into subnormal numbers, whose arithmetic is
// ~100 times slower on x86; such a velocity moves no coordinate of a real box, so it is set to
// zero (deterministically, unlike a flush-to-zero CPU mode).
inline double limited_velocity(double v, double limit) noexcept {
  v = v > limit ? limit : v;
  v = v < -limit ? -limit : v;
  return std::abs(v) < kNegligibleVelocity ? 0.0 : v;  // one test: a sign-dependent one mispredicts
}

// The same, two coordinates at a time (each lane the scalar arithmetic above).
inline detail::F64x2 limited_velocity(detail::F64x2 v, detail::F64x2 limit) noexcept {
  v = v > limit ? limit : v;
  v = v < -limit ? -limit : v;
  const detail::U64x2 magnitude = std::bit_cast<detail::U64x2>(v) & 0x7fffffffffffffffULL;
  const detail::F64x2 tiny = {kNegligibleVelocity, kNegligibleVelocity};
  return std::bit_cast<detail::F64x2>(magnitude) < tiny ? detail::F64x2{0.0, 0.0} : v;
}

inline detail::F64x2 load2(const double* p) noexcept {
  detail::F64x2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store2(double* p, detail::F64x2 v) noexcept { std::memcpy(p, &v, sizeof v); }

// Moves one coordinate by the clamped velocity `vd` and applies the bound handling; returns true
// when the coordinate left [lo, hi] under BoundHandling::random, for the caller to redraw (the
// generator stays out of this function so that it can live in registers).
inline bool place_coordinate(double& x, double& v, double vd, double lo, double hi, double limit,
                             BoundHandling bounds) noexcept {
  vd = limited_velocity(vd, limit);
  double xd = x + vd;
  if (xd < lo || xd > hi) [[unlikely]] {
    switch (bounds) {
      case BoundHandling::absorb:
        xd = std::clamp(xd, lo, hi);
        vd = 0.0;
        break;
      case BoundHandling::reflect:
        xd = xd < lo ? lo + (lo - xd) : hi - (xd - hi);
        xd = std::clamp(xd, lo, hi);  // a step longer than the range cannot reflect back in
        vd = -vd;
        break;
      case BoundHandling::random:
        return true;
    }
  }
  v = vd;
  x = xd;
  return false;
}

}  // namespace

Swarm::Swarm(Problem problem, Options options)
    : problem_(std::move(problem)), options_(std::move(options)), random_(options_.seed) {
  problem_.validate();
  check_options(problem_, options_);
  size_ = options_.swarm_size;
  dimension_ = problem_.dimension();
  use_cache_ = options_.cache && problem_.all_integer();

  lower_.resize(dimension_);
  upper_.resize(dimension_);
  is_integer_.resize(dimension_);
  space_size_ = use_cache_ ? 1.0 : kInf;
  for (std::size_t d = 0; d < dimension_; ++d) {
    const auto& v = problem_.variables[d];
    const bool integer = v.kind == VariableKind::integer;
    is_integer_[d] = integer;
    lower_(d) = integer ? v.lower - 0.5 : v.lower;
    upper_(d) = integer ? v.upper + 0.5 : v.upper;
    if (use_cache_) space_size_ *= v.upper - v.lower + 1.0;
  }
  range_ = upper_ - lower_;
  range_norm_ = range_.norm();
  velocity_limit_ = options_.velocity_clamp > 0.0 ? Eigen::VectorXd(options_.velocity_clamp * range_)
                                                  : Eigen::VectorXd::Constant(dimension_, kInf);

  switch (options_.velocity) {
    case VelocityRule::inertia:
      cognitive_ = options_.cognitive.value_or(2.0);
      social_ = options_.social.value_or(2.0);
      break;
    case VelocityRule::constriction:
      cognitive_ = options_.cognitive.value_or(2.05);
      social_ = options_.social.value_or(2.05);
      break;
    case VelocityRule::spso2011:
      cognitive_ = options_.cognitive.value_or(kSpsoAcceleration);
      social_ = options_.social.value_or(kSpsoAcceleration);
      break;
    case VelocityRule::comprehensive_learning:
      cognitive_ = options_.cognitive.value_or(kClpsoAcceleration);
      social_ = options_.social.value_or(kClpsoSocial);
      break;
  }

  // K of the inertia schedules: the iteration limit, else ceil(budget / swarm size).
  const auto& stop = options_.stopping;
  if (stop.max_iterations > 0)
    inertia_horizon_ = stop.max_iterations;
  else if (stop.max_evaluations > 0)
    inertia_horizon_ = (stop.max_evaluations + size_ - 1) / size_;
  if (options_.velocity == VelocityRule::inertia && options_.inertia != InertiaSchedule::constant &&
      inertia_horizon_ == 0)
    throw std::invalid_argument(
        "pso::Options: the linear and sigmoid inertia schedules need stopping.max_iterations or "
        "stopping.max_evaluations (they define the horizon K)");

  positions_.resize(size_, dimension_);
  velocities_.resize(size_, dimension_);
  personal_best_.resize(size_, dimension_);
  personal_best_fitness_ = Eigen::VectorXd::Constant(size_, kInf);
  decoded_.resize(size_, dimension_);
  fitness_ = Eigen::VectorXd::Zero(size_);
  evaluated_.assign(size_, 0);
  std::size_t neighbour_count = 0;
  if (options_.local_search_stall > 0)
    for (const auto& v : problem_.variables) neighbour_count += static_cast<std::size_t>(v.upper - v.lower);
  neighbours_.resize(static_cast<Eigen::Index>(neighbour_count), dimension_);
  neighbour_fitness_.resize(static_cast<Eigen::Index>(neighbour_count));
  neighbour_evaluated_.assign(neighbour_count, 0);
  neighbour_row_.assign(neighbour_count, 0);
  batch_.resize(std::max(size_, neighbour_count), dimension_);
  batch_fitness_.resize(std::max(size_, neighbour_count));
  batch_row_.assign(size_, 0);
  key_.assign(dimension_, 0);
  local_best_.assign(size_, 0);
  centroid_.resize(dimension_);
  direction_.resize(dimension_);
  best_.position = Eigen::VectorXd::Zero(dimension_);
  best_.fitness = kInf;
  best_internal_ = Eigen::VectorXd::Zero(dimension_);
  if (inertia_horizon_ > 0) records_.reserve(inertia_horizon_ + 1);  // no growth inside a run
  if (options_.velocity == VelocityRule::comprehensive_learning) {
    exemplar_.resize(size_ * dimension_);
    exemplar_offset_.resize(size_ * dimension_);
    for (std::size_t i = 0; i < size_; ++i)  // own personal best until the first move draws
      std::fill_n(exemplar_.begin() + static_cast<std::ptrdiff_t>(i * dimension_), dimension_,
                  static_cast<std::uint32_t>(i));
    update_exemplar_offsets();
    learning_stall_.assign(size_, 0);
    // CLPSO's learning probability: low for the first particles (mostly their own best), high for
    // the last (mostly others'), so the swarm holds both kinds of learners.
    learning_probability_.resize(size_);
    const double pmin = options_.learning_probability_min, pmax = options_.learning_probability_max;
    for (std::size_t i = 0; i < size_; ++i) {
      const double t = size_ > 1 ? static_cast<double>(i) / static_cast<double>(size_ - 1) : 0.0;
      learning_probability_[i] = pmin + (pmax - pmin) * std::expm1(10.0 * t) / std::expm1(10.0);
    }
  }

  // The coefficient lanes are seeded from the main generator first (a zero lane would stay zero;
  // for a 256-bit random state that has probability 2^-256, but it costs one test).
  for (auto& word : coefficient_words_) word = random_.next();
  for (std::size_t lane = 0; lane < 2; ++lane)
    if ((coefficient_words_[4 * lane] | coefficient_words_[4 * lane + 1] | coefficient_words_[4 * lane + 2] |
         coefficient_words_[4 * lane + 3]) == 0)
      coefficient_words_[4 * lane] = 1;

  // Initial positions: injected ones first, then uniform in the box; then the velocities (a
  // fixed drawing order keeps the seed meaningful).
  for (std::size_t i = 0; i < size_; ++i)
    for (std::size_t d = 0; d < dimension_; ++d)
      positions_(i, d) = i < options_.initial_positions.size()
                             ? options_.initial_positions[i][d]
                             : random_.uniform(lower_(d), upper_(d));
  for (std::size_t i = 0; i < size_; ++i)
    for (std::size_t d = 0; d < dimension_; ++d) {
      const double x = positions_(i, d);
      // SPSO-2011 draws v in [lower − x, upper − x]; the classic rules half of a random
      // difference, so that the first move stays inside the box.
      const double v = options_.velocity == VelocityRule::spso2011
                           ? random_.uniform(lower_(d) - x, upper_(d) - x)
                           : 0.5 * (random_.uniform(lower_(d), upper_(d)) - x);
      velocities_(i, d) = std::clamp(v, -velocity_limit_(d), velocity_limit_(d));
    }
  personal_best_ = positions_;

  // Informant links as "j informs" lists of fixed capacity (no N × N matrix: swarms of
  // thousands of particles stay small). Every particle informs itself.
  const std::size_t n = size_;
  switch (options_.topology) {
    case Topology::global_best:
      link_capacity_ = 0;  // handled without lists
      break;
    case Topology::ring:
      link_capacity_ = 3;
      break;
    case Topology::von_neumann:
      link_capacity_ = 5;
      break;
    case Topology::adaptive_random:
      link_capacity_ = options_.informants + 1;
      break;
  }
  links_.assign(n * link_capacity_, 0);
  link_count_.assign(n, 0);
  switch (options_.topology) {
    case Topology::global_best:
      break;
    case Topology::ring:
      for (std::size_t i = 0; i < n; ++i) {
        add_link(i, i);
        add_link(i, (i + n - 1) % n);
        add_link(i, (i + 1) % n);
      }
      break;
    case Topology::von_neumann: {
      std::size_t rows = 1;
      for (std::size_t r = 1; r * r <= n; ++r)
        if (n % r == 0) rows = r;
      const std::size_t cols = n / rows;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t r = i / cols, c = i % cols;
        add_link(i, i);
        add_link(i, ((r + rows - 1) % rows) * cols + c);
        add_link(i, ((r + 1) % rows) * cols + c);
        add_link(i, r * cols + (c + cols - 1) % cols);
        add_link(i, r * cols + (c + 1) % cols);
      }
      break;
    }
    case Topology::adaptive_random:
      draw_adaptive_links();
      break;
  }
  started_ = std::chrono::steady_clock::now();
}

void Swarm::add_link(std::size_t from, std::size_t to) noexcept {
  std::size_t* list = links_.data() + from * link_capacity_;
  std::size_t& count = link_count_[from];
  for (std::size_t k = 0; k < count; ++k)
    if (list[k] == to) return;  // duplicates carry no information
  if (count < link_capacity_) list[count++] = to;
}

void Swarm::draw_adaptive_links() {
  // SPSO-2011: each particle informs itself and `informants` particles drawn with replacement.
  std::fill(link_count_.begin(), link_count_.end(), std::size_t{0});
  for (std::size_t j = 0; j < size_; ++j) {
    add_link(j, j);
    for (std::size_t k = 0; k < options_.informants; ++k) add_link(j, random_.below(size_));
  }
}

double Swarm::elapsed_s() const {
  return elapsed_before_s_ +
         std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

double Swarm::inertia_weight(std::size_t k) const noexcept {
  const double ws = options_.inertia_start, we = options_.inertia_end;
  const double big_k = static_cast<double>(inertia_horizon_);
  switch (options_.inertia) {
    case InertiaSchedule::constant:
      return ws;
    case InertiaSchedule::linear:
      return ws - (ws - we) * std::min(1.0, static_cast<double>(k) / big_k);
    case InertiaSchedule::sigmoid: {
      // SDIW (SPEC §5): u = 10^(log10 K − 2); exp overflowing to inf gives w = we, not NaN.
      const double u = std::pow(10.0, std::log10(big_k) - 2.0);
      return (ws - we) / (1.0 + std::exp(u * (static_cast<double>(k) - options_.sigmoid_n * big_k))) + we;
    }
  }
  return ws;
}

void Swarm::compute_local_bests() {
  const std::size_t n = size_;
  if (options_.topology == Topology::global_best) {
    std::size_t g = 0;
    for (std::size_t j = 1; j < n; ++j)
      if (personal_best_fitness_(j) < personal_best_fitness_(g)) g = j;
    std::fill(local_best_.begin(), local_best_.end(), g);
    return;
  }
  // Each particle follows the best personal best among those that inform it (itself
  // included); scanning informers in increasing index with a strict < keeps the lowest index
  // on ties.
  for (std::size_t i = 0; i < n; ++i) local_best_[i] = i;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t* list = links_.data() + j * link_capacity_;
    for (std::size_t k = 0; k < link_count_[j]; ++k) {
      const std::size_t i = list[k];
      if (personal_best_fitness_(j) < personal_best_fitness_(local_best_[i])) local_best_[i] = j;
    }
  }
}

void Swarm::draw_exemplars(std::size_t i, Random& random) noexcept {
  // CLPSO (Liang et al. 2006): each dimension learns, with probability Pc_i, from the better
  // personal best of two other particles drawn at random (a tournament), else from i's own; at
  // least one dimension learns from another particle.
  std::uint32_t* exemplar = exemplar_.data() + i * dimension_;
  const auto own = static_cast<std::uint32_t>(i);
  if (size_ < 2) {
    std::fill_n(exemplar, dimension_, own);
    std::size_t* offset = exemplar_offset_.data() + i * dimension_;
    for (std::size_t d = 0; d < dimension_; ++d) offset[d] = d;  // own row, particle 0
    return;
  }
  // Locals for the generator and the sizes: through the reference and the members, every draw
  // stored and reloaded the generator state (the exemplar stores may alias neither the locals).
  Random generator = random;
  const std::size_t n = size_, dim = dimension_;
  const double* fitness = personal_best_fitness_.data();
  const auto other = [&]() -> std::size_t {
    const auto j = static_cast<std::size_t>(generator.below(n - 1));
    return j >= i ? j + 1 : j;
  };
  const auto tournament = [&]() -> std::uint32_t {
    const std::size_t a = other(), b = other();
    return static_cast<std::uint32_t>(fitness[b] < fitness[a] ? b : a);
  };
  bool learns_from_others = false;
  const double pc = learning_probability_[i];
  double u1 = 0.0, u2 = 0.0;  // the halves of one draw serve two dimensions
  for (std::size_t d = 0; d < dim; ++d) {
    if (d % 2 == 0) generator.uniform_pair(u1, u2);
    if ((d % 2 == 0 ? u1 : u2) < pc) {
      exemplar[d] = tournament();
      learns_from_others = true;
    } else {
      exemplar[d] = own;
    }
  }
  if (!learns_from_others) exemplar[generator.below(dim)] = tournament();
  random = generator;
  std::size_t* offset = exemplar_offset_.data() + i * dim;
  for (std::size_t d = 0; d < dim; ++d) offset[d] = exemplar[d] * dim + d;
}

void Swarm::update_exemplar_offsets() noexcept {
  for (std::size_t k = 0; k < exemplar_.size(); ++k)
    exemplar_offset_[k] = exemplar_[k] * dimension_ + k % dimension_;
}

void Swarm::move_particles() {
  compute_local_bests();
  const std::size_t k = iteration_ - 2;  // moves done before this one (the first move is k = 0)
  double w = 0.0;
  switch (options_.velocity) {
    case VelocityRule::inertia: w = inertia_weight(k); break;
    case VelocityRule::constriction: w = kConstrictionChi; break;
    case VelocityRule::spso2011: w = kSpsoInertia; break;
    case VelocityRule::comprehensive_learning: {
      // CLPSO's linear 0.9 → 0.4 over the horizon; no horizon: the constriction factor, stable.
      const double ws = options_.inertia_start, we = options_.inertia_end;
      w = inertia_horizon_ > 0
              ? ws - (ws - we) * std::min(1.0, static_cast<double>(k) / static_cast<double>(inertia_horizon_))
              : kConstrictionChi;
      break;
    }
  }
  last_inertia_ = w;
  // One instantiation per rule and bound handling, so that the per-coordinate loop carries no
  // test of either (measured: the generic loop computed both rules' expressions and selected).
  const auto with_bounds = [&]<VelocityRule kRule>() {
    switch (options_.bounds) {
      case BoundHandling::absorb: dispatch_move<kRule, BoundHandling::absorb>(w); break;
      case BoundHandling::reflect: dispatch_move<kRule, BoundHandling::reflect>(w); break;
      case BoundHandling::random: dispatch_move<kRule, BoundHandling::random>(w); break;
    }
  };
  switch (options_.velocity) {
    case VelocityRule::inertia: with_bounds.template operator()<VelocityRule::inertia>(); break;
    case VelocityRule::constriction: with_bounds.template operator()<VelocityRule::constriction>(); break;
    case VelocityRule::spso2011: with_bounds.template operator()<VelocityRule::spso2011>(); break;
    case VelocityRule::comprehensive_learning:
      with_bounds.template operator()<VelocityRule::comprehensive_learning>();
      break;
  }
  if (options_.mutation_probability > 0.0) mutate_integer_coordinates();
}

void Swarm::mutate_integer_coordinates() noexcept {
  // Turbulence (Options::mutation_probability): with probability p an integer coordinate jumps to
  // another value of its range, uniformly, so a converged swarm keeps trying single-code changes
  // of the vectors it holds, as an evolution strategy's mutation does. One uniform per integer
  // coordinate, particle by particle, from the swarm's own generator: the stream does not depend
  // on how the batch is evaluated.
  const double probability = options_.mutation_probability;
  Random random = random_;
  const std::size_t n = size_, dim = dimension_;
  double* decoded = decoded_.data();  // column-major: the move already wrote this iteration's batch
  const bool from_personal_best = options_.mutation_centre == MutationCentre::personal_best;
  for (std::size_t i = 0; i < n; ++i) {
    double* x = positions_.row(static_cast<Eigen::Index>(i)).data();
    double* v = velocities_.row(static_cast<Eigen::Index>(i)).data();
    const double* best = personal_best_.row(static_cast<Eigen::Index>(i)).data();
    bool returned = false;  // personal_best: x already holds the personal best's codes
    for (std::size_t d = 0; d < dim; ++d) {
      if (!is_integer_[d]) continue;
      if (!(random.uniform() < probability)) continue;
      const double lo = problem_.variables[d].lower, hi = problem_.variables[d].upper;
      const auto others = static_cast<std::uint64_t>(hi - lo);  // values other than the current
      if (others == 0) continue;
      if (from_personal_best && !returned) {
        for (std::size_t e = 0; e < dim; ++e) {
          if (!is_integer_[e]) continue;
          x[e] = decode_integer(best[e], problem_.variables[e].lower, problem_.variables[e].upper);
          v[e] = 0.0;
          decoded[e * n + i] = x[e];
        }
        returned = true;
      }
      const double current = decode_integer(x[d], lo, hi);
      double value = lo + static_cast<double>(random.below(others));
      if (value >= current) value += 1.0;  // skip the current value: every other one equally likely
      x[d] = value;
      v[d] = 0.0;
      decoded[d * n + i] = value;
    }
  }
  random_ = random;
}

#if PSFC_PSO_AVX2_DISPATCH
// The same loop compiled for AVX2 (VEX-encoded two-lane operations: three-operand forms need
// none of SSE2's register copies). Each operation is the same IEEE operation on the same lanes,
// and FMA is not enabled (nor contraction, -ffp-contract=off), so the results are bit-identical.
template <VelocityRule kRule, BoundHandling kBounds>
__attribute__((target("avx2"))) void Swarm::move_with_avx2(double w) {
  move_with<kRule, kBounds, true>(w);
}
#endif

template <VelocityRule kRule, BoundHandling kBounds>
void Swarm::dispatch_move(double w) {
#if PSFC_PSO_AVX2_DISPATCH
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  if (has_avx2) {
    move_with_avx2<kRule, kBounds>(w);
    return;
  }
#endif
  move_with<kRule, kBounds>(w);
}

template <VelocityRule kRule, BoundHandling kBounds, bool kWide>
inline __attribute__((always_inline)) void Swarm::move_with(double w) {
  const double c1 = cognitive_, c2 = social_;

  const std::size_t n_dim = dimension_;
  const double* lower = lower_.data();
  const double* upper = upper_.data();
  const double* range = range_.data();
  const double* limit = velocity_limit_.data();
  const double* personal_best = personal_best_.data();  // row-major: particle j, dimension d at j·D + d
  double* offset = centroid_.data();  // scratch: G − x of SPSO-2011
  double* direction = direction_.data();
  constexpr BoundHandling bounds = kBounds;
  // A local copy keeps the generator state in registers (stores through the double pointers
  // below cannot alias it, but the compiler cannot see that for a member).
  Random random = random_;
  detail::LaneRandom lanes(coefficient_words_);
  double* decoded = decoded_.data();
  // Locals, not members: the stores below go through memcpy, which may alias any member, so a
  // member would be reloaded in every coordinate's iteration.
  const std::size_t n = size_;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t l = local_best_[i];
    double* x = positions_.row(static_cast<Eigen::Index>(i)).data();
    double* v = velocities_.row(static_cast<Eigen::Index>(i)).data();
    const double* p = personal_best_.row(static_cast<Eigen::Index>(i)).data();
    const double* g = personal_best_.row(static_cast<Eigen::Index>(l)).data();
    // The moved coordinates also go to this particle's row of the (column-major) batch matrix,
    // straight from registers: evaluate_batch then decodes in place instead of copying.
    double* batch = decoded + i;
    // Each coordinate is drawn, updated, clamped and moved in one pass, in registers: staging
    // the draws in arrays and re-reading them as vectors stalls on store forwarding.
    // True when coordinate d left the box under BoundHandling::random: the caller redraws it.
    const auto place = [x, v, lower, upper, limit](std::size_t d, double vd) {
      return place_coordinate(x[d], v[d], vd, lower[d], upper[d], limit[d], kBounds);
    };
    const auto redraw = [x, v, lower, upper](Random& generator, std::size_t d) {
      x[d] = generator.uniform(lower[d], upper[d]);
      v[d] = 0.0;
    };
    switch (kRule) {
      case VelocityRule::inertia:
      case VelocityRule::constriction:
      case VelocityRule::comprehensive_learning: {
        constexpr bool learning = kRule == VelocityRule::comprehensive_learning;
        constexpr bool constricted = kRule == VelocityRule::constriction;
        if (learning && (iteration_ == 2 || learning_stall_[i] >= options_.refresh_gap)) {
          // New exemplars in the first move and after refresh_gap iterations without a better
          // personal best (CLPSO's refreshing gap m).
          draw_exemplars(i, random);
          learning_stall_[i] = 0;
        }
        // exemplar_offset_: the exemplar's row offset plus d, kept with exemplar_.
        const std::size_t* exemplar = learning ? exemplar_offset_.data() + i * n_dim : nullptr;
        // The attractor a_d: the own personal best, or for CLPSO the exemplar's (SPEC §5; Liang
        // et al. 2006). inertia and CLPSO: v = w·v + c1·r1·(a − x) + c2·r2·(l − x);
        // constriction: v = χ·(v + c1·r1·(a − x) + c2·r2·(l − x)). Two coordinates at a time,
        // r1 and r2 the halves of one two-lane draw.
        const auto attractor = [&](std::size_t d) { return learning ? personal_best[exemplar[d]] : p[d]; };
        const detail::F64x2 wv = {w, w}, c1v = {c1, c1}, c2v = {c2, c2};
        std::size_t d = 0;
        if constexpr (kWide && bounds != BoundHandling::random) {
          // Four coordinates at a time (AVX2): two two-lane draws, the first for d and d + 1,
          // the second for d + 2 and d + 3, exactly as two rounds of the loop below; every lane
          // is the same arithmetic as there. No helper functions: 256-bit values stay inside this
          // AVX2-compiled body.
          using F4 = double __attribute__((vector_size(32)));
          using I4 = std::int64_t __attribute__((vector_size(32)));
          using U4 = std::uint64_t __attribute__((vector_size(32)));
          const F4 w4 = {w, w, w, w}, c14 = {c1, c1, c1, c1}, c24 = {c2, c2, c2, c2};
          const F4 tiny = {kNegligibleVelocity, kNegligibleVelocity, kNegligibleVelocity, kNegligibleVelocity};
          const F4 zero = {0.0, 0.0, 0.0, 0.0};
          for (; d + 4 <= n_dim; d += 4) {
            const detail::U64x2 b0 = lanes.next(), b1 = lanes.next();
            const detail::F64x2 h0 = detail::LaneRandom::high_uniform(b0), l0 = detail::LaneRandom::low_uniform(b0);
            const detail::F64x2 h1 = detail::LaneRandom::high_uniform(b1), l1 = detail::LaneRandom::low_uniform(b1);
            const F4 r1 = {h0[0], h0[1], h1[0], h1[1]}, r2 = {l0[0], l0[1], l1[0], l1[1]};
            F4 xv, vv, gv, lim, lo, hi;
            std::memcpy(&xv, x + d, sizeof xv);
            std::memcpy(&vv, v + d, sizeof vv);
            std::memcpy(&gv, g + d, sizeof gv);
            std::memcpy(&lim, limit + d, sizeof lim);
            std::memcpy(&lo, lower + d, sizeof lo);
            std::memcpy(&hi, upper + d, sizeof hi);
            const F4 av = {attractor(d), attractor(d + 1), attractor(d + 2), attractor(d + 3)};
            F4 vd = constricted ? w4 * (vv + c14 * r1 * (av - xv) + c24 * r2 * (gv - xv))
                                : w4 * vv + c14 * r1 * (av - xv) + c24 * r2 * (gv - xv);
            vd = vd > lim ? lim : vd;  // limited_velocity, lane by lane
            vd = vd < -lim ? -lim : vd;
            U4 bits;  // memcpy, not bit_cast: a 256-bit return value outside AVX changes the ABI
            std::memcpy(&bits, &vd, sizeof bits);
            bits &= 0x7fffffffffffffffULL;
            F4 magnitude;
            std::memcpy(&magnitude, &bits, sizeof bits);
            vd = magnitude < tiny ? zero : vd;
            const F4 xd = xv + vd;
            const I4 below = xd < lo, above = xd > hi, outside = below | above;
            F4 xb, vb;
            if (bounds == BoundHandling::absorb) {
              xb = below ? lo : xd;
              xb = above ? hi : xb;
              vb = outside ? zero : vd;
            } else {
              xb = below ? lo + (lo - xd) : xd;
              xb = above ? hi - (xd - hi) : xb;
              xb = xb < lo ? lo : xb;
              xb = xb > hi ? hi : xb;
              vb = outside ? -vd : vd;
            }
            std::memcpy(v + d, &vb, sizeof vb);
            std::memcpy(x + d, &xb, sizeof xb);
            batch[d * n] = xb[0];
            batch[(d + 1) * n] = xb[1];
            batch[(d + 2) * n] = xb[2];
            batch[(d + 3) * n] = xb[3];
          }
        }
        for (; d + 2 <= n_dim; d += 2) {
          const detail::U64x2 bits = lanes.next();
          const detail::F64x2 r1 = detail::LaneRandom::high_uniform(bits), r2 = detail::LaneRandom::low_uniform(bits);
          const detail::F64x2 xv = load2(x + d), vv = load2(v + d), gv = load2(g + d);
          const detail::F64x2 av = {attractor(d), attractor(d + 1)};
          const detail::F64x2 raw = constricted ? wv * (vv + c1v * r1 * (av - xv) + c2v * r2 * (gv - xv))
                                                : wv * vv + c1v * r1 * (av - xv) + c2v * r2 * (gv - xv);
          const detail::F64x2 vd = limited_velocity(raw, load2(limit + d));
          const detail::F64x2 xd = xv + vd, lo = load2(lower + d), hi = load2(upper + d);
          const detail::I64x2 below = xd < lo, above = xd > hi, outside = below | above;
          if (bounds == BoundHandling::absorb) {
            // Branch-free, each lane exactly place_coordinate's absorb (a branch on "a particle is
            // at its bound" mispredicts on objectives that push it there).
            detail::F64x2 xb = below ? lo : xd;
            xb = above ? hi : xb;
            store2(v + d, outside ? detail::F64x2{0.0, 0.0} : vd);
            store2(x + d, xb);
            batch[d * n] = xb[0];
            batch[(d + 1) * n] = xb[1];
          } else if (bounds == BoundHandling::reflect) {
            detail::F64x2 xb = below ? lo + (lo - xd) : xd;
            xb = above ? hi - (xd - hi) : xb;
            xb = xb < lo ? lo : xb;  // a step longer than the range cannot reflect back in
            xb = xb > hi ? hi : xb;
            store2(v + d, outside ? -vd : vd);
            store2(x + d, xb);
            batch[d * n] = xb[0];
            batch[(d + 1) * n] = xb[1];
          } else {
            if ((outside[0] | outside[1]) == 0) [[likely]] {
              store2(v + d, vd);
              store2(x + d, xd);
            } else {
              for (std::size_t lane = 0; lane < 2; ++lane)  // in order: random redraws stay fixed
                if (place(d + lane, raw[lane])) [[unlikely]] redraw(random, d + lane);
            }
            batch[d * n] = x[d];
            batch[(d + 1) * n] = x[d + 1];
          }
        }
        if (d < n_dim) {  // odd dimension: the first lane of one more draw
          const detail::U64x2 bits = lanes.next();
          const double r1 = detail::LaneRandom::high_uniform(bits)[0], r2 = detail::LaneRandom::low_uniform(bits)[0];
          const double a = attractor(d);
          const double raw = constricted ? w * (v[d] + c1 * r1 * (a - x[d]) + c2 * r2 * (g[d] - x[d]))
                                         : w * v[d] + c1 * r1 * (a - x[d]) + c2 * r2 * (g[d] - x[d]);
          if (place(d, raw)) [[unlikely]] redraw(random, d);
          batch[d * n] = x[d];
        }
        break;
      }
      case VelocityRule::spso2011: {
        // Centre G and radius |G − x| in range-scaled coordinates.
        double radius_sq = 0.0, dir_sq = 0.0;
        for (std::size_t d = 0; d < n_dim; ++d) {
          offset[d] = l == i ? c1 * (p[d] - x[d]) / 2.0 : (c1 * (p[d] - x[d]) + c2 * (g[d] - x[d])) / 3.0;
          const double scaled = offset[d] / range[d];
          radius_sq += scaled * scaled;
        }
        for (std::size_t d = 0; d < n_dim; ++d) {
          direction[d] = random.normal();
          dir_sq += direction[d] * direction[d];
        }
        // Radius uniform in [0, |G − x|], not uniform in volume (U^(1/D)): volume-uniform points
        // lie near the surface in 10-D and more, and the swarm then stagnates (measured on the
        // 10-D sphere: 58 after 20,000 evaluations instead of 1e-16).
        const double radius = std::sqrt(radius_sq) * random.uniform();
        const double scale = dir_sq > 0.0 ? radius / std::sqrt(dir_sq) : 0.0;
        for (std::size_t d = 0; d < n_dim; ++d) {
          if (place(d, w * v[d] + offset[d] + scale * direction[d] * range[d])) [[unlikely]] redraw(random, d);
          batch[d * n] = x[d];
        }
        break;
      }
    }
  }
  coefficient_words_ = lanes.words();
  random_ = random;
}

void Swarm::evaluate_batch() {
  // Continuous columns as they are; after the first iteration the move has written them.
  if (iteration_ == 1) decoded_ = positions_;
  for (std::size_t d = 0; d < dimension_; ++d) {
    if (!is_integer_[d]) continue;
    const double lo = problem_.variables[d].lower, hi = problem_.variables[d].upper;
    double* column = decoded_.col(static_cast<Eigen::Index>(d)).data();
    for (std::size_t i = 0; i < size_; ++i) column[i] = decode_integer(column[i], lo, hi);
  }
  evaluations_ += evaluate_rows(decoded_, size_, fitness_, evaluated_, batch_row_);
}

// The first `count` rows of `candidates` through the batch function, within the evaluation
// budget (rows past it are not evaluated: evaluated[i] = 0); cached or not. Returns the
// distinct evaluations made.
std::size_t Swarm::evaluate_rows(const Eigen::MatrixXd& candidates, std::size_t count, Eigen::VectorXd& fitness,
                                 std::vector<char>& evaluated, std::vector<std::ptrdiff_t>& batch_row) {
  if (use_cache_) return evaluate_cached(candidates, count, fitness, evaluated, batch_row);
  const std::size_t budget = options_.stopping.max_evaluations;
  const std::size_t m = budget > 0 ? std::min(count, budget - evaluations_) : count;
  const auto rows = static_cast<Eigen::Index>(m);
  if (rows == candidates.rows()) {
    problem_.fitness(candidates, fitness);
  } else {
    problem_.fitness(candidates.topRows(rows), fitness.head(rows));
  }
  for (std::size_t i = 0; i < count; ++i) evaluated[i] = i < m;
  return m;
}

// Cached all-integer rows: only distinct, never seen vectors reach the batch function, in the
// order of their first row; rows past the evaluation budget are not evaluated. Returns the
// distinct evaluations made and counts the cache hits.
std::size_t Swarm::evaluate_cached(const Eigen::MatrixXd& candidates, std::size_t count, Eigen::VectorXd& fitness,
                                   std::vector<char>& evaluated, std::vector<std::ptrdiff_t>& batch_row) {
  const std::size_t budget = options_.stopping.max_evaluations;
  std::size_t m = 0;
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t d = 0; d < dimension_; ++d) key_[d] = static_cast<std::int64_t>(candidates(i, d));
    if (const auto hit = cache_.find(key_); hit != cache_.end()) {
      batch_row[i] = -1;
      fitness(i) = hit->second;
      continue;
    }
    std::ptrdiff_t row = -1;
    for (std::size_t r = 0; r < m && row < 0; ++r)
      if (batch_.row(static_cast<Eigen::Index>(r)) == candidates.row(static_cast<Eigen::Index>(i)))
        row = static_cast<std::ptrdiff_t>(r);
    if (row < 0) {
      if (budget > 0 && evaluations_ + m >= budget) {
        batch_row[i] = -2;  // over the budget: not evaluated in this (last) iteration
        continue;
      }
      batch_.row(static_cast<Eigen::Index>(m)) = candidates.row(static_cast<Eigen::Index>(i));
      row = static_cast<std::ptrdiff_t>(m++);
    }
    batch_row[i] = row;
  }
  if (m > 0) {
    const auto rows = static_cast<Eigen::Index>(m);
    problem_.fitness(batch_.topRows(rows), batch_fitness_.head(rows));
    for (std::size_t r = 0; r < m; ++r) {
      for (std::size_t d = 0; d < dimension_; ++d)
        key_[d] = static_cast<std::int64_t>(batch_(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(d)));
      cache_.emplace(key_, batch_fitness_(static_cast<Eigen::Index>(r)));
    }
  }
  std::size_t new_rows_seen = 0;  // first row of each batch row is an evaluation, the rest hits
  for (std::size_t i = 0; i < count; ++i) {
    const std::ptrdiff_t row = batch_row[i];
    evaluated[i] = row != -2;
    if (row == -1) {
      ++cache_hits_;
    } else if (row >= 0) {
      fitness(i) = batch_fitness_(row);
      if (static_cast<std::size_t>(row) == new_rows_seen)
        ++new_rows_seen;  // rows are numbered in order of first appearance
      else
        ++cache_hits_;
    }
  }
  return m;
}

bool Swarm::local_search_due() const noexcept {
  const std::size_t after = options_.local_search_stall;
  return after > 0 && iteration_ > 1 && (descending_ || (stall_ >= after && !best_polished_));
}

// Options::local_search_stall: one steepest-descent step from the best over its one-coordinate
// neighbours. The particles do not move; the improvement reaches them through the personal best
// of the particle that held the best, so the topology spreads it as any other.
void Swarm::local_search_step() {
  std::size_t m = 0;
  for (std::size_t d = 0; d < dimension_; ++d) {
    const double lo = problem_.variables[d].lower, hi = problem_.variables[d].upper;
    for (double value = lo; value <= hi; value += 1.0) {
      if (value == best_.position(static_cast<Eigen::Index>(d))) continue;
      neighbours_.row(static_cast<Eigen::Index>(m)) = best_.position.transpose();
      neighbours_(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(d)) = value;
      ++m;
    }
  }
  evaluations_ += evaluate_rows(neighbours_, m, neighbour_fitness_, neighbour_evaluated_, neighbour_row_);
  std::ptrdiff_t winner = -1;
  for (std::size_t r = 0; r < m; ++r)
    if (neighbour_evaluated_[r] && neighbour_fitness_(static_cast<Eigen::Index>(r)) < best_.fitness &&
        (winner < 0 || neighbour_fitness_(static_cast<Eigen::Index>(r)) < neighbour_fitness_(winner)))
      winner = static_cast<std::ptrdiff_t>(r);
  if (winner < 0) {
    descending_ = false;
    best_polished_ = true;
    ++stall_;
    return;
  }
  Eigen::Index owner = 0;  // the first particle with the lowest personal-best fitness
  for (Eigen::Index i = 1; i < static_cast<Eigen::Index>(size_); ++i)
    if (personal_best_fitness_(i) < personal_best_fitness_(owner)) owner = i;
  best_.fitness = neighbour_fitness_(winner);
  best_.position = neighbours_.row(winner).transpose();
  best_internal_ = best_.position;  // integer coordinates: the value is the centre of its basin
  personal_best_.row(owner) = neighbours_.row(winner);
  personal_best_fitness_(owner) = best_.fitness;
  if (!learning_stall_.empty()) learning_stall_[static_cast<std::size_t>(owner)] = 0;
  descending_ = true;
  best_polished_ = false;
  stall_ = 0;
}

void Swarm::update_bests() {
  bool improved = false;
  for (std::size_t i = 0; i < size_; ++i) {
    if (!evaluated_[i]) continue;
    const auto row = static_cast<Eigen::Index>(i);
    if (fitness_(row) < personal_best_fitness_(row)) {
      personal_best_fitness_(row) = fitness_(row);
      personal_best_.row(row) = positions_.row(row);
      if (!learning_stall_.empty()) learning_stall_[i] = 0;
    } else if (!learning_stall_.empty()) {
      ++learning_stall_[i];
    }
    if (fitness_(row) < best_.fitness) {
      best_.fitness = fitness_(row);
      best_.position = decoded_.row(row).transpose();
      best_internal_ = positions_.row(row).transpose();
      improved = true;
    }
  }
  stall_ = improved ? 0 : stall_ + 1;
  if (improved) best_polished_ = false;
  if (options_.topology == Topology::adaptive_random && !improved) draw_adaptive_links();
}

// The record's diversity (record.hpp): mean distance to the centroid over the range's norm.
// Plain loops over the contiguous rows, in exactly the summation order of the Eigen 3.4
// expression it replaces (SSE2 packets of two), so that every record keeps its bits:
//   centroid = positions.colwise().sum() / n: column pairs (d, d + 1) as two-lane sums, row 0
//   first, then rows in groups of four added as ((a + b) + (c + d)) up to row (n − 1) & ~3,
//   then the remaining rows one at a time; an odd last column is summed row by row.
//   distance_i = sqrt(sum_d (x_id − c_d)²) and the sum of the distances: in index order.
// tests/pso/test_record.cpp compares both forms bit for bit.
double Swarm::diversity() noexcept {
  const std::size_t n = size_, dim = dimension_;
  const double* x = positions_.data();
  double* c = centroid_.data();
  const std::size_t grouped_end = (n - 1) & ~std::size_t{3};
  std::size_t d = 0;
  for (; d + 2 <= dim; d += 2) {
    detail::F64x2 sum = load2(x + d);
    std::size_t i = 1;
    for (; i < grouped_end; i += 4)
      sum = sum + ((load2(x + i * dim + d) + load2(x + (i + 1) * dim + d)) +
                   (load2(x + (i + 2) * dim + d) + load2(x + (i + 3) * dim + d)));
    for (; i < n; ++i) sum = sum + load2(x + i * dim + d);
    store2(c + d, sum);
  }
  if (d < dim) {
    double sum = x[d];
    for (std::size_t i = 1; i < n; ++i) sum += x[i * dim + d];
    c[d] = sum;
  }
  const double count = static_cast<double>(n);
  for (d = 0; d < dim; ++d) c[d] /= count;

  // Four rows at a time, one per lane of two two-lane sums: each lane still adds its row's
  // squares in index order, but the four dependency chains overlap.
  double spread = 0.0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const double* r0 = x + i * dim;
    const double* r1 = r0 + dim;
    const double* r2 = r1 + dim;
    const double* r3 = r2 + dim;
    detail::F64x2 sum01 = {0.0, 0.0}, sum23 = {0.0, 0.0};
    for (std::size_t k = 0; k < dim; ++k) {
      const detail::F64x2 centre = {c[k], c[k]};
      const detail::F64x2 diff01 = detail::F64x2{r0[k], r1[k]} - centre;
      const detail::F64x2 diff23 = detail::F64x2{r2[k], r3[k]} - centre;
      sum01 = sum01 + diff01 * diff01;
      sum23 = sum23 + diff23 * diff23;
    }
    spread += std::sqrt(sum01[0]);
    spread += std::sqrt(sum01[1]);
    spread += std::sqrt(sum23[0]);
    spread += std::sqrt(sum23[1]);
  }
  for (; i < n; ++i) {
    const double* row = x + i * dim;
    double sum_sq = 0.0;
    for (std::size_t k = 0; k < dim; ++k) {
      const double diff = row[k] - c[k];
      sum_sq += diff * diff;
    }
    spread += std::sqrt(sum_sq);
  }
  return spread / count / range_norm_;
}

const IterationRecord& Swarm::step() {
  if (done()) throw std::logic_error("pso::Swarm::step: the run has ended (" +
                                     std::string(to_string(stop_reason_)) + ")");
  ++iteration_;
  last_inertia_ = 0.0;
  const bool local = local_search_due();
  if (local) {
    local_search_step();
  } else {
    if (iteration_ > 1) move_particles();
    evaluate_batch();
    update_bests();
  }

  IterationRecord record;
  record.iteration = iteration_;
  record.evaluations = evaluations_;
  record.cache_hits = cache_hits_;
  record.best = best_.fitness;
  double sum = 0.0;
  std::size_t count = 0;
  const Eigen::VectorXd& fitness = local ? neighbour_fitness_ : fitness_;
  const std::vector<char>& evaluated = local ? neighbour_evaluated_ : evaluated_;
  for (std::size_t i = 0; i < evaluated.size(); ++i)
    if (evaluated[i]) {
      sum += fitness(static_cast<Eigen::Index>(i));
      ++count;
    }
  record.mean = count > 0 ? sum / static_cast<double>(count) : 0.0;
  record.diversity = diversity();
  record.inertia = last_inertia_;
  record.elapsed_s = elapsed_s();
  records_.push_back(record);
  check_stopping();
  return records_.back();
}

void Swarm::check_stopping() {
  const auto& s = options_.stopping;
  if (best_.fitness <= s.target_fitness)
    stop_reason_ = StopReason::target_fitness;
  else if (s.max_evaluations > 0 && evaluations_ >= s.max_evaluations)
    stop_reason_ = StopReason::max_evaluations;
  else if (use_cache_ && static_cast<double>(cache_.size()) >= space_size_)
    stop_reason_ = StopReason::space_exhausted;
  else if (s.max_iterations > 0 && iteration_ >= s.max_iterations)
    stop_reason_ = StopReason::max_iterations;
  else if (s.stall_iterations > 0 && stall_ >= s.stall_iterations)
    stop_reason_ = StopReason::stall;
  else if (s.wall_time_s > 0.0 && records_.back().elapsed_s >= s.wall_time_s)
    stop_reason_ = StopReason::wall_time;
}

Result Swarm::run(const Observer& observer) {
  const auto& s = options_.stopping;
  const bool bounded_by_iterations = s.max_iterations > 0 || s.stall_iterations > 0 || s.wall_time_s > 0.0;
  const bool bounded = bounded_by_iterations || (!use_cache_ && s.max_evaluations > 0);
  if (!bounded && !observer)
    throw std::invalid_argument(
        use_cache_ ? "pso::Swarm::run: a cached integer problem needs max_iterations, "
                     "stall_iterations, wall_time_s or an observer to be sure to end"
                   : "pso::Swarm::run: no stopping criterion and no observer: the run would not end");
  while (!done()) {
    const IterationRecord& record = step();
    if (observer && !observer(record) && !done()) stop_reason_ = StopReason::callback;
  }
  return result();
}

Result Swarm::result() const {
  Result r;
  r.best_position = best_.position;
  r.best_fitness = best_.fitness;
  r.records = records_;
  r.stop_reason = stop_reason_;
  r.evaluations = evaluations_;
  r.cache_hits = cache_hits_;
  return r;
}

}  // namespace psfc::pso
