// The move of every particle: one pass per particle over its coordinates, in registers, for
// each rule and bound handling (velocity.hpp), and on x86-64 the same loop compiled for AVX2,
// chosen once at run time.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "lane_random.hpp"
#include "two_lanes.hpp"
#include "velocity.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__AVX2__)
#define PSFC_PSO_AVX2_DISPATCH 1
#else
#define PSFC_PSO_AVX2_DISPATCH 0
#endif

namespace psfc::pso::detail {
namespace {

constexpr double kNegligibleVelocity = 1e-280;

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
inline F64x2 limited_velocity(F64x2 v, F64x2 limit) noexcept {
  v = v > limit ? limit : v;
  v = v < -limit ? -limit : v;
  const U64x2 magnitude = std::bit_cast<U64x2>(v) & 0x7fffffffffffffffULL;
  const F64x2 tiny = {kNegligibleVelocity, kNegligibleVelocity};
  return std::bit_cast<F64x2>(magnitude) < tiny ? F64x2{0.0, 0.0} : v;
}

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

struct VelocityUpdate::Move {
  std::size_t size, dimension;
  double* positions;               // row-major, as the particle matrices
  double* velocities;
  const double* personal_best;
  const double* personal_best_fitness;
  double* decoded;                 // column-major: the batch
  const std::size_t* local_best;
  const double* lower;
  const double* upper;
  const double* range;
  const double* limit;
  Exemplars* exemplars;            // comprehensive_learning only
  bool first_move;
  Random& random;
};

template <VelocityRule kRule, BoundHandling kBounds, bool kWide>
inline __attribute__((always_inline)) void VelocityUpdate::move_with(const Move& m, double w) {
  const double c1 = cognitive_, c2 = social_;

  const std::size_t n_dim = m.dimension;
  const double* lower = m.lower;
  const double* upper = m.upper;
  const double* range = m.range;
  const double* limit = m.limit;
  const double* personal_best = m.personal_best;  // row-major: particle j, dimension d at j·D + d
  double* offset = offset_.data();  // scratch: G − x of SPSO-2011
  double* direction = direction_.data();
  constexpr BoundHandling bounds = kBounds;
  // A local copy keeps the generator state in registers (stores through the double pointers
  // below cannot alias it, but the compiler cannot see that for a reference).
  Random random = m.random;
  LaneRandom lanes(coefficient_words_);
  double* decoded = m.decoded;
  // Locals, not members of m: the stores below go through memcpy, which may alias any member,
  // so a member would be reloaded in every coordinate's iteration.
  const std::size_t n = m.size;
  double* const positions = m.positions;
  double* const velocities = m.velocities;
  const std::size_t* const local_best = m.local_best;
  Exemplars* const exemplars = m.exemplars;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t l = local_best[i];
    double* x = positions + i * n_dim;
    double* v = velocities + i * n_dim;
    const double* p = personal_best + i * n_dim;
    const double* g = personal_best + l * n_dim;
    // The moved coordinates also go to this particle's row of the (column-major) batch matrix,
    // straight from registers: the swarm then decodes in place instead of copying.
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
        if (learning && exemplars->due(i, m.first_move)) exemplars->refresh(i, random, m.personal_best_fitness);
        // The exemplar's row offset plus d, kept with the exemplars.
        const std::size_t* exemplar = learning ? exemplars->offsets(i) : nullptr;
        // The attractor a_d: the own personal best, or for CLPSO the exemplar's (SPEC §5; Liang
        // et al. 2006). inertia and CLPSO: v = w·v + c1·r1·(a − x) + c2·r2·(l − x);
        // constriction: v = χ·(v + c1·r1·(a − x) + c2·r2·(l − x)). Two coordinates at a time,
        // r1 and r2 the halves of one two-lane draw.
        const auto attractor = [&](std::size_t d) { return learning ? personal_best[exemplar[d]] : p[d]; };
        const F64x2 wv = {w, w}, c1v = {c1, c1}, c2v = {c2, c2};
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
            const U64x2 b0 = lanes.next(), b1 = lanes.next();
            const F64x2 h0 = LaneRandom::high_uniform(b0), l0 = LaneRandom::low_uniform(b0);
            const F64x2 h1 = LaneRandom::high_uniform(b1), l1 = LaneRandom::low_uniform(b1);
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
          const U64x2 bits = lanes.next();
          const F64x2 r1 = LaneRandom::high_uniform(bits), r2 = LaneRandom::low_uniform(bits);
          const F64x2 xv = load2(x + d), vv = load2(v + d), gv = load2(g + d);
          const F64x2 av = {attractor(d), attractor(d + 1)};
          const F64x2 raw = constricted ? wv * (vv + c1v * r1 * (av - xv) + c2v * r2 * (gv - xv))
                                                : wv * vv + c1v * r1 * (av - xv) + c2v * r2 * (gv - xv);
          const F64x2 vd = limited_velocity(raw, load2(limit + d));
          const F64x2 xd = xv + vd, lo = load2(lower + d), hi = load2(upper + d);
          const I64x2 below = xd < lo, above = xd > hi, outside = below | above;
          if (bounds == BoundHandling::absorb) {
            // Branch-free, each lane exactly place_coordinate's absorb (a branch on "a particle is
            // at its bound" mispredicts on objectives that push it there).
            F64x2 xb = below ? lo : xd;
            xb = above ? hi : xb;
            store2(v + d, outside ? F64x2{0.0, 0.0} : vd);
            store2(x + d, xb);
            batch[d * n] = xb[0];
            batch[(d + 1) * n] = xb[1];
          } else if (bounds == BoundHandling::reflect) {
            F64x2 xb = below ? lo + (lo - xd) : xd;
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
          const U64x2 bits = lanes.next();
          const double r1 = LaneRandom::high_uniform(bits)[0], r2 = LaneRandom::low_uniform(bits)[0];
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
  m.random = random;
}

#if PSFC_PSO_AVX2_DISPATCH
// The same loop compiled for AVX2 (VEX-encoded two-lane operations: three-operand forms need
// none of SSE2's register copies). Each operation is the same IEEE operation on the same lanes,
// and FMA is not enabled (nor contraction, -ffp-contract=off), so the results are bit-identical.
template <VelocityRule kRule, BoundHandling kBounds>
__attribute__((target("avx2"))) void VelocityUpdate::move_with_avx2(const Move& m, double w) {
  move_with<kRule, kBounds, true>(m, w);
}
#endif

template <VelocityRule kRule, BoundHandling kBounds>
void VelocityUpdate::dispatch_move(const Move& m, double w) {
#if PSFC_PSO_AVX2_DISPATCH
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  if (has_avx2) {
    move_with_avx2<kRule, kBounds>(m, w);
    return;
  }
#endif
  move_with<kRule, kBounds>(m, w);
}

void VelocityUpdate::move(Particles& particles, const SearchBox& box, const std::vector<std::size_t>& local_best,
                          Exemplars* exemplars, bool first_move, double w, Random& random) {
  const Move m{particles.size(),
               particles.dimension(),
               particles.positions.data(),
               particles.velocities.data(),
               particles.personal_best.data(),
               particles.personal_best_fitness.data(),
               particles.decoded.data(),
               local_best.data(),
               box.lower.data(),
               box.upper.data(),
               box.range.data(),
               box.velocity_limit.data(),
               exemplars,
               first_move,
               random};
  // One instantiation per rule and bound handling, so that the per-coordinate loop carries no
  // test of either (measured: the generic loop computed both rules' expressions and selected).
  const auto with_bounds = [&]<VelocityRule kRule>() {
    switch (bounds_) {
      case BoundHandling::absorb: dispatch_move<kRule, BoundHandling::absorb>(m, w); break;
      case BoundHandling::reflect: dispatch_move<kRule, BoundHandling::reflect>(m, w); break;
      case BoundHandling::random: dispatch_move<kRule, BoundHandling::random>(m, w); break;
    }
  };
  switch (rule_) {
    case VelocityRule::inertia: with_bounds.template operator()<VelocityRule::inertia>(); break;
    case VelocityRule::constriction: with_bounds.template operator()<VelocityRule::constriction>(); break;
    case VelocityRule::spso2011: with_bounds.template operator()<VelocityRule::spso2011>(); break;
    case VelocityRule::comprehensive_learning:
      with_bounds.template operator()<VelocityRule::comprehensive_learning>();
      break;
  }
}

}  // namespace psfc::pso::detail
