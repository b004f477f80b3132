#pragma once
// A small portable, serialisable random generator: xoshiro256** 1.0 (Blackman & Vigna) seeded
// through splitmix64, with hand-written uniform and normal conversions. The std distributions
// are not specified bit for bit and differ between standard libraries; these are, so a seed
// gives the same run everywhere (SPEC §5: "one seed fixes the whole run").

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace psfc::pso {

/// Everything the generator needs to continue exactly where it stopped.
struct RandomState {
  std::array<std::uint64_t, 4> words{};  ///< xoshiro256** state words (never all zero)
  bool has_spare_normal = false;         ///< the polar method makes normals in pairs: one is kept
  double spare_normal = 0.0;             ///< the kept normal deviate (valid when has_spare_normal)
};

class Random {
 public:
  /// Seeds all state words from successive splitmix64(seed) outputs, as the xoshiro authors
  /// recommend.
  explicit Random(std::uint64_t seed = 0) noexcept {
    std::uint64_t s = seed;
    for (auto& w : state_.words) w = splitmix64(s);
  }
  explicit Random(const RandomState& state) noexcept : state_(state) {}

  const RandomState& state() const noexcept { return state_; }

  /// Next 64 random bits.
  std::uint64_t next() noexcept { return step(state_.words.data()); }

  /// Fills `first[0..n)` and `second[0..n)` with uniforms in [0, 1) of 32-bit resolution, two
  /// per 64-bit draw (high and low half): the swarm update needs two per coordinate.
  void fill_uniform_pairs(double* first, double* second, std::size_t n) noexcept {
    for (std::size_t d = 0; d < n; ++d) uniform_pair(first[d], second[d]);
  }

  /// Uniform in [0, 1): the top 53 bits scaled by 2^-53 (exact, no rounding up to 1).
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Two uniforms in [0, 1) with 32-bit resolution from one draw (the high and the low half):
  /// the swarm update needs two per coordinate.
  void uniform_pair(double& first, double& second) noexcept { split(next(), first, second); }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

  /// Uniform integer in [0, n), n > 0, without bias: Lemire's multiply-shift with rejection
  /// (2019), which needs a division only in the rare case that a rejection is possible.
  std::uint64_t below(std::uint64_t n) noexcept {
    __extension__ using u128 = unsigned __int128;
    u128 m = static_cast<u128>(next()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
      while (low < threshold) {
        m = static_cast<u128>(next()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }

  /// Standard normal deviate by Marsaglia's polar method (needs only log and sqrt, which are
  /// correctly rounded or deterministic in the C library, unlike std::normal_distribution).
  double normal() noexcept {
    if (state_.has_spare_normal) {
      state_.has_spare_normal = false;
      return state_.spare_normal;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    state_.spare_normal = v * factor;
    state_.has_spare_normal = true;
    return u * factor;
  }

 private:
  static void split(std::uint64_t r, double& first, double& second) noexcept {
    first = static_cast<double>(r >> 32) * 0x1.0p-32;
    second = static_cast<double>(r & 0xffffffffULL) * 0x1.0p-32;
  }
  // One xoshiro256** step of the lane whose four words start at s.
  static std::uint64_t step(std::uint64_t* s) noexcept {
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
  static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x) noexcept {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  RandomState state_;
};

}  // namespace psfc::pso
