// The counter-based noise generator: a pure function of its key (SPEC §2 noise).
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "psfc/eval/noise.hpp"

using namespace psfc::eval;

TEST_CASE("noise: same key - same bits - any field of the key changes the value", "[noise]") {
  const NoiseKey key{42, 3, 17, 1000, 5, 2};
  const double value = standard_normal(key);
  CHECK(standard_normal(key) == value);
  std::set<double> seen{value};
  for (int field = 0; field < 6; ++field) {
    NoiseKey other = key;
    switch (field) {
      case 0: other.seed += 1; break;
      case 1: other.field_index += 1; break;
      case 2: other.rollout_index += 1; break;
      case 3: other.step += 1; break;
      case 4: other.sonar += 1; break;
      default: other.ray += 1; break;
    }
    const double v = standard_normal(other);
    CHECK(v != value);
    seen.insert(v);
  }
  CHECK(seen.size() == 7);
  // Swapping the values of two fields is a different key.
  CHECK(standard_normal({1, 2, 0, 0, 0, 0}) != standard_normal({2, 1, 0, 0, 0, 0}));
  CHECK(standard_normal({0, 0, 0, 0, 1, 0}) != standard_normal({0, 0, 0, 0, 0, 1}));
}

TEST_CASE("noise: standard normal statistics over 200k keys", "[noise]") {
  const int n = 200000;
  double sum = 0.0, sum_sq = 0.0;
  int within_one = 0, within_two = 0;
  for (int i = 0; i < n; ++i) {
    const NoiseKey key{7, static_cast<std::uint64_t>(i % 15), static_cast<std::uint64_t>(i / 15 % 40),
                       static_cast<std::uint64_t>(i / 600), static_cast<std::uint32_t>(i % 16),
                       static_cast<std::uint32_t>(i % 3)};
    const double z = standard_normal(key);
    sum += z;
    sum_sq += z * z;
    within_one += std::fabs(z) < 1.0;
    within_two += std::fabs(z) < 2.0;
  }
  const double mean = sum / n;
  const double variance = sum_sq / n - mean * mean;
  // Standard errors at n = 2e5: mean 0.0022, variance 0.0032, fractions ~0.001; 4–5 sigma bounds.
  CHECK(std::fabs(mean) < 0.01);
  CHECK(variance == Approx(1.0).margin(0.015));
  CHECK(within_one / double(n) == Approx(0.682689).margin(0.005));
  CHECK(within_two / double(n) == Approx(0.954500).margin(0.003));
}

TEST_CASE("noise: uniform bits map into the unit interval", "[noise]") {
  CHECK(unit_uniform(0) == 0.0);
  CHECK(unit_uniform(~0ull) < 1.0);
  CHECK(unit_uniform(~0ull) > 0.9999999);
  CHECK(splitmix64(0) != splitmix64(1));
}
