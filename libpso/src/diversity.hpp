#pragma once
// The iteration record's diversity (record.hpp): the particles' mean distance to their centroid
// divided by the box diagonal.

#include <Eigen/Core>

#include "particles.hpp"

namespace psfc::pso::detail {

/// `centroid` (sized to the dimension) is scratch. Plain loops in exactly the summation order
/// of the Eigen 3.4 expression it replaces, so that every record keeps its bits (see the .cpp).
double diversity(const ParticleMatrix& positions, Eigen::VectorXd& centroid, double range_norm) noexcept;

}  // namespace psfc::pso::detail
