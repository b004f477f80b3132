#pragma once
// The box the particles move in, in internal coordinates: a continuous dimension is its
// [lower, upper], an integer one {lo..hi} is [lo − 0.5, hi + 0.5] and is decoded by rounding
// (SPEC §5), so every integer has a basin of width 1.

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "psfc/pso/problem.hpp"

namespace psfc::pso::detail {

/// Decoding of an integer coordinate: basin [k − 0.5, k + 0.5) for every k, and the top bound
/// upper + 0.5 itself belongs to `upper`, so the decoded value never leaves [lower, upper].
inline double decode_integer(double x, double lower, double upper) noexcept {
  return std::clamp(std::floor(x + 0.5), lower, upper);
}

struct SearchBox {
  SearchBox() = default;
  /// `velocity_clamp`: Options::velocity_clamp, the velocity limit as a fraction of the range
  /// (≤ 0: none, the limit is infinite).
  SearchBox(const Problem& problem, double velocity_clamp);

  Eigen::VectorXd lower, upper, range;  // per dimension, internal coordinates
  Eigen::VectorXd velocity_limit;       // per dimension, the largest |v|
  double range_norm = 0.0;              // |range|, the box diagonal (the diversity's scale)
  std::vector<char> is_integer;         // per dimension
};

}  // namespace psfc::pso::detail
