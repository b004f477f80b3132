// Counter-based random numbers for sensor noise (SPEC §2 "noise", [chosen]): every value is a
// pure function of its key, so it never depends on threads, call order or what else was drawn.
#pragma once

#include <cstdint>

namespace psfc::eval {

/// Everything a noise sample is keyed by. Two samples with the same key are the same bits.
struct NoiseKey {
  std::uint64_t seed = 0;           ///< the run's seed
  std::uint64_t field_index = 0;    ///< which field of the experiment
  std::uint64_t rollout_index = 0;  ///< which rollout (e.g. particle) on that field
  std::uint64_t step = 0;           ///< simulation step within the rollout
  std::uint32_t sonar = 0;          ///< sonar 0..15
  std::uint32_t ray = 0;            ///< ray of the beam 0..2
};

/// The splitmix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// 64 well-mixed bits of the key: each field is folded in through splitmix64 in turn, so
/// changing any one field changes the result.
[[nodiscard]] constexpr std::uint64_t hash_key(const NoiseKey& key) noexcept {
  std::uint64_t h = splitmix64(key.seed);
  h = splitmix64(h ^ key.field_index);
  h = splitmix64(h ^ key.rollout_index);
  h = splitmix64(h ^ key.step);
  h = splitmix64(h ^ ((static_cast<std::uint64_t>(key.sonar) << 32) | key.ray));
  return h;
}

/// A uniform double in [0, 1) from the top 53 bits.
[[nodiscard]] constexpr double unit_uniform(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// A standard normal sample (mean 0, std 1) for the key, by Box–Muller from two uniforms
/// drawn from the key's hash.
[[nodiscard]] double standard_normal(const NoiseKey& key) noexcept;

}  // namespace psfc::eval
