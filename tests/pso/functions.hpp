#pragma once
// Shifted test functions as batch fitnesses, minimum 0 at the shift.

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <psfc/pso/pso.hpp>

namespace psfc::pso::test {

using Positions = Eigen::Ref<const Eigen::MatrixXd>;
using Fitness = Eigen::Ref<Eigen::VectorXd>;

// A fixed shift inside ±0.6·bound, spread over the dimensions (golden-ratio sequence).
inline Eigen::VectorXd shift(Eigen::Index dim, double bound) {
  Eigen::VectorXd o(dim);
  for (Eigen::Index d = 0; d < dim; ++d) {
    const double t = std::fmod(0.6180339887498949 * static_cast<double>(d + 1), 1.0);
    o(d) = 0.6 * bound * (2.0 * t - 1.0);
  }
  return o;
}

inline BatchFitness shifted_sphere(Eigen::VectorXd o) {
  return [o](const Positions& x, Fitness f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) f(i) = (x.row(i).transpose() - o).squaredNorm();
  };
}

inline BatchFitness shifted_rosenbrock(Eigen::VectorXd o) {
  return [o](const Positions& x, Fitness f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      double s = 0.0;
      for (Eigen::Index d = 0; d + 1 < x.cols(); ++d) {
        const double z = x(i, d) - o(d) + 1.0, z1 = x(i, d + 1) - o(d + 1) + 1.0;
        s += 100.0 * (z * z - z1) * (z * z - z1) + (z - 1.0) * (z - 1.0);
      }
      f(i) = s;
    }
  };
}

inline BatchFitness shifted_rastrigin(Eigen::VectorXd o) {
  return [o](const Positions& x, Fitness f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      double s = 10.0 * static_cast<double>(x.cols());
      for (Eigen::Index d = 0; d < x.cols(); ++d) {
        const double z = x(i, d) - o(d);
        s += z * z - 10.0 * std::cos(2.0 * std::numbers::pi * z);
      }
      f(i) = s;
    }
  };
}

// Everything of two records except the wall-clock time.
inline bool same_record(const IterationRecord& a, const IterationRecord& b) {
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  return a.iteration == b.iteration && a.evaluations == b.evaluations &&
         a.cache_hits == b.cache_hits && bits(a.best) == bits(b.best) &&
         bits(a.mean) == bits(b.mean) && bits(a.diversity) == bits(b.diversity) &&
         bits(a.inertia) == bits(b.inertia);
}

inline bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a(i)) != std::bit_cast<std::uint64_t>(b(i))) return false;
  return true;
}

inline bool same_result(const Result& a, const Result& b) {
  if (!same_bits(a.best_position, b.best_position)) return false;
  if (std::bit_cast<std::uint64_t>(a.best_fitness) != std::bit_cast<std::uint64_t>(b.best_fitness)) return false;
  if (a.stop_reason != b.stop_reason || a.evaluations != b.evaluations || a.cache_hits != b.cache_hits)
    return false;
  if (a.records.size() != b.records.size()) return false;
  for (std::size_t k = 0; k < a.records.size(); ++k)
    if (!same_record(a.records[k], b.records[k])) return false;
  return true;
}

}  // namespace psfc::pso::test
