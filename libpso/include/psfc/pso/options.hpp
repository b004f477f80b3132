#pragma once
// How the swarm searches: every setting is a named field with its default (SPEC §5). As JSON:
// options_json.hpp; the names of the enums' values: names.hpp.
//
//   pso::Options o;                                   // the defaults below
//   o.velocity = pso::VelocityRule::inertia;
//   o.inertia = pso::InertiaSchedule::sigmoid;         // needs a horizon:
//   o.stopping.max_iterations = 600;
//   o.local_search_stall = 3;                          // integer problems: polish the best

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "psfc/pso/names.hpp"

namespace psfc::pso {

/// Velocity update rule.
enum class VelocityRule {
  /// v = w·v + c1·r1·(p − x) + c2·r2·(l − x), w from the inertia schedule (Shi & Eberhart).
  inertia,
  /// v = χ·(v + c1·r1·(p − x) + c2·r2·(l − x)), χ = 0.7298, c1 = c2 = 2.05 (Clerc & Kennedy).
  constriction,
  /// SPSO-2011 (Clerc): v = w·v + x' − x, x' a random point in the hypersphere around
  /// G = x + c·(p + l − 2x)/3 of radius |G − x|, w = 1/(2 ln 2), c = 0.5 + ln 2. Deviation: the
  /// point is at a uniform random direction and a radius uniform in [0, |G − x|] (denser near
  /// G), not uniform in volume, which stagnates from about 10 dimensions on. The sphere is
  /// drawn in coordinates scaled by each dimension's range so that mixed ranges are fair.
  spso2011,
  /// Comprehensive learning (CLPSO, Liang, Qin, Suganthan & Baskar 2006) with a social term:
  /// v_d = w·v_d + c1·r_d·(p_{f(d),d} − x_d) + c2·r'_d·(l_d − x_d). Each dimension d learns from
  /// the personal best of one exemplar particle f(d): with probability Pc_i the better of two
  /// random other particles (a tournament), else the particle itself, and at least one dimension
  /// from another; Pc_i = Pc_min + (Pc_max − Pc_min)·(e^{10·i/(N−1)} − 1)/(e^10 − 1) rises over
  /// the particle index i. A particle whose personal best has not improved for `refresh_gap`
  /// iterations draws new exemplars. w falls linearly from inertia_start to inertia_end over the
  /// horizon K (CLPSO's 0.9 → 0.4), or is χ = 0.7298 when the run has no iteration or evaluation
  /// limit. c1 = 1.49445 (CLPSO's c); c2 = 1.0 towards l, the informants' best of the topology
  /// as in the other rules: without it (`social` = 0, CLPSO as published) the swarm learns only
  /// from exemplars and converges too slowly in 30-D (c2 chosen by measurement:
  /// results/baseline-functions.md).
  comprehensive_learning,
};

/// Inertia weight schedule of the inertia rule over the iteration limit K (SPEC §5).
enum class InertiaSchedule {
  constant,  ///< w = inertia_start throughout
  linear,    ///< w falls linearly from inertia_start at k = 0 to inertia_end at k = K, then stays
  /// Sigmoid decreasing inertia weight (SDIW), the paper's "modified PSO":
  /// w_k = (w_s − w_e)/(1 + exp(u·(k − n·K))) + w_e, u = 10^(log10 K − 2), n = sigmoid_n.
  sigmoid,
};

/// Who informs whom: each particle follows the best personal best among its informants.
enum class Topology {
  global_best,      ///< every particle informs every particle
  ring,             ///< particle i is informed by i − 1, i and i + 1 (indices wrap)
  von_neumann,      ///< a rows × cols torus (rows = largest divisor of the size ≤ √size): the
                    ///< four grid neighbours and itself
  adaptive_random,  ///< SPSO-2011: each particle informs itself and `informants` random
                    ///< particles; the links are re-drawn after an iteration that did not
                    ///< improve the swarm's best
};

/// What happens to a coordinate that leaves its box (for integer dimensions the box is
/// [lower − 0.5, upper + 0.5], SPEC §5).
enum class BoundHandling {
  absorb,   ///< clamp the coordinate to the bound and zero that velocity component
  reflect,  ///< mirror the coordinate at the bound and reverse that velocity component
  random,   ///< redraw the coordinate uniformly in its range and zero that velocity component
};

/// What a mutation (Options::mutation_probability) changes.
enum class MutationCentre {
  position,       ///< the selected codes of the particle's current position jump; the rest stay
  /// A particle with at least one selected code first returns to its personal best (every
  /// integer coordinate, velocity zeroed there) and the selected codes then jump away from the
  /// personal best's: it evaluates a neighbour of its best vector, as an evolution strategy's
  /// offspring is a mutated parent.
  personal_best,
};

/// When a run ends; the first criterion met wins. Each has an "off" value, the default.
struct Stopping {
  std::size_t max_iterations = 0;   ///< iterations (one batch each); 0 = off
  std::size_t max_evaluations = 0;  ///< distinct fitness evaluations; the last batch is cut to
                                    ///< meet it exactly; 0 = off
  double target_fitness = -std::numeric_limits<double>::infinity();  ///< stop when best ≤ this;
                                                                     ///< −inf = off
  std::size_t stall_iterations = 0;  ///< stop after this many iterations in a row without a
                                     ///< strictly better best; 0 = off
  double wall_time_s = 0.0;          ///< seconds of run time (checked after each iteration);
                                     ///< 0 = off
};

/// All settings of a run. The defaults are one setting for continuous problems, not tuned per
/// function: comprehensive learning with the social term, the von Neumann topology and a
/// velocity clamp of 0.2 of the range (results/baseline-functions.md). For integer problems the
/// inertia rule with the sigmoid schedule is the more reliable choice, with local search and
/// mutation (results/baseline-rules.md); both integer steps are off by default.
struct Options {
  std::size_t swarm_size = 40;                          ///< particles
  VelocityRule velocity = VelocityRule::comprehensive_learning;  ///< velocity update rule
  /// Schedule of the inertia rule (comprehensive_learning always falls linearly, see there).
  InertiaSchedule inertia = InertiaSchedule::constant;
  double inertia_start = 0.9;  ///< w at k = 0 (and the constant w), dimensionless; also CLPSO's
  double inertia_end = 0.4;    ///< w at k = K for linear, sigmoid and CLPSO, dimensionless
  double sigmoid_n = 0.25;     ///< SDIW: fraction n of K at which w is halfway, dimensionless
  /// Cognitive (personal best) coefficient c1; unset = the rule's own: 2.0 for inertia, 2.05 for
  /// constriction, 0.5 + ln 2 for spso2011, 1.49445 for comprehensive_learning.
  std::optional<double> cognitive;
  /// Social (informants' best) coefficient c2; unset = the rule's own, as for `cognitive`
  /// (comprehensive_learning: 1.0; 0 = CLPSO as published).
  std::optional<double> social;
  /// comprehensive_learning: iterations without a better personal best after which a particle
  /// draws new exemplars (CLPSO's refreshing gap m), at least 1.
  std::size_t refresh_gap = 7;
  /// comprehensive_learning: learning probability Pc of the first particle, in [0, 1].
  double learning_probability_min = 0.05;
  /// comprehensive_learning: learning probability Pc of the last particle, in [0, 1].
  double learning_probability_max = 0.5;
  Topology topology = Topology::von_neumann;  ///< informant links
  std::size_t informants = 3;  ///< adaptive_random: particles each particle informs (K)
  /// Velocity limit per dimension as a fraction of that dimension's range (0.2 by measurement);
  /// ≤ 0 = no clamp.
  double velocity_clamp = 0.2;
  BoundHandling bounds = BoundHandling::absorb;  ///< what a coordinate out of its box does
  Stopping stopping;                             ///< when the run ends
  std::uint64_t seed = 0;                        ///< fixes the whole run (any thread count)
  /// Positions (in problem units, one value per dimension, inside the bounds; integers for
  /// integer dimensions) given to the first particles instead of random ones, e.g. a known good
  /// point, so the result is never worse than it (SPEC §5).
  std::vector<std::vector<double>> initial_positions;
  /// Mutation (turbulence) of integer dimensions, per coordinate per iteration, in [0, 1]; 0 = off
  /// (the default: no draw is made, every run is bit-identical to one without the option).
  /// After each move, every integer coordinate of every particle is, with this probability,
  /// reset to a different value of its range drawn uniformly (the centre of that value's
  /// basin) and its velocity component zeroed; continuous dimensions are never mutated. Draws
  /// come from the swarm's generator in particle and dimension order, after the move. Why: on
  /// integer problems the plain swarm settles in whichever basin its particles first agree on;
  /// mutating keeps it trying single-value changes of the vectors it holds, as an evolution
  /// strategy does. Not in SPEC §5; measured with local_search_stall in results/baseline-rules.md.
  double mutation_probability = 0.0;
  MutationCentre mutation_centre = MutationCentre::position;  ///< what a mutation changes
  /// Local search on the swarm's best (a memetic step on the integer dimensions; integer or
  /// mixed problems), 0 = off (the default: every run is bit-identical to one without the
  /// option). When the best has not improved for this many iterations in a row, the next
  /// iteration moves no particle: its batch is the best's neighbourhood, every vector differing
  /// from it in one integer coordinate (each other value of that coordinate's range, Σ (upper −
  /// lower) rows over the integer dimensions; continuous coordinates stay the best's), cached
  /// (all-integer problems) and budgeted like any batch). A better neighbour becomes the best and the personal best of the particle that held
  /// the best (the first with the lowest personal-best fitness), and the descent goes on from it
  /// in the next iteration; when no neighbour is better, the best is a local optimum and the
  /// swarm moves again until it finds a new best and that stalls in turn. A local-search
  /// iteration counts as an iteration (records, limits, the inertia schedule) with inertia 0.
  /// Why: rounding makes the fitness flat between integer values, and the swarm rarely tries
  /// the single-value changes that finish a search. Not in SPEC §5; measured with mutation in
  /// results/baseline-rules.md.
  std::size_t local_search_stall = 0;
  /// Fitness cache for all-integer problems: a particle decoding to an already evaluated vector
  /// is not evaluated again. Ignored when any dimension is continuous.
  bool cache = true;
};

}  // namespace psfc::pso
