// Summary statistics the benchmark tools report over their seeds.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace psfc::tools {

/// The median of a non-empty sample: the middle value for an odd size; for an even size the
/// mean of the two middle values, 0.5·(v[n/2 − 1] + v[n/2]) once sorted, so that it is the
/// same number as Python's statistics.median, which scripts/baseline_rules.py pools runs with.
[[nodiscard]] inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace psfc::tools
