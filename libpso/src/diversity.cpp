#include "diversity.hpp"

#include <cmath>
#include <cstddef>

#include "two_lanes.hpp"

namespace psfc::pso::detail {

// The order of the sums is the one of the Eigen 3.4 expression
//   centroid = positions.colwise().sum() / n;  mean of |x_i − centroid| over the rows
// with SSE2 packets of two:
//   centroid: column pairs (d, d + 1) as two-lane sums, row 0 first, then rows in groups of four
//   added as ((a + b) + (c + d)) up to row (n − 1) & ~3, then the remaining rows one at a time;
//   an odd last column is summed row by row.
//   distance_i = sqrt(sum_d (x_id − c_d)²) and the sum of the distances: in index order.
// tests/pso/test_record.cpp compares both forms bit for bit.
double diversity(const ParticleMatrix& positions, Eigen::VectorXd& centroid, double range_norm) noexcept {
  const auto n = static_cast<std::size_t>(positions.rows()), dim = static_cast<std::size_t>(positions.cols());
  const double* x = positions.data();
  double* c = centroid.data();
  const std::size_t grouped_end = (n - 1) & ~std::size_t{3};
  std::size_t d = 0;
  for (; d + 2 <= dim; d += 2) {
    F64x2 sum = load2(x + d);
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
    F64x2 sum01 = {0.0, 0.0}, sum23 = {0.0, 0.0};
    for (std::size_t k = 0; k < dim; ++k) {
      const F64x2 centre = {c[k], c[k]};
      const F64x2 diff01 = F64x2{r0[k], r1[k]} - centre;
      const F64x2 diff23 = F64x2{r2[k], r3[k]} - centre;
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
  return spread / count / range_norm;
}

}  // namespace psfc::pso::detail
