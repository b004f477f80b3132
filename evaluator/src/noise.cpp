#include "psfc/eval/noise.hpp"

#include <cmath>
#include <numbers>

namespace psfc::eval {

double standard_normal(const NoiseKey& key) noexcept {
  const std::uint64_t h1 = hash_key(key);
  const std::uint64_t h2 = splitmix64(h1 ^ 0xD1B54A32D192ED03ull);
  const double u1 = 1.0 - unit_uniform(h1);  // (0, 1]: log stays finite
  const double u2 = unit_uniform(h2);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace psfc::eval
