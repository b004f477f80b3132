// The iteration record's diversity (record.hpp) is computed with plain loops in libpso; here it
// is recomputed from the state's positions with the Eigen expression libpso used before, and
// the two must agree bit for bit (odd dimensions, swarm sizes that are not multiples of four,
// every velocity rule and bound handling).
#include <catch2/catch.hpp>

#include "functions.hpp"

#include <Eigen/Dense>

using namespace psfc::pso;
using nlohmann::json;

namespace {
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

double eigen_diversity(const json& state, double range_norm) {
  const json& rows = state.at("positions");
  RowMajor x(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.at(0).size()));
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index d = 0; d < x.cols(); ++d) x(i, d) = rows.at(i).at(d).get<double>();
  const auto n = static_cast<double>(x.rows());
  const Eigen::VectorXd centroid = x.colwise().sum().transpose() / n;
  const double spread = (x.rowwise() - centroid.transpose()).rowwise().norm().sum();
  return spread / n / range_norm;
}
}  // namespace

TEST_CASE("record diversity equals the Eigen expression bit for bit") {
  const auto rule = GENERATE(VelocityRule::inertia, VelocityRule::spso2011, VelocityRule::comprehensive_learning);
  const auto bounds = GENERATE(BoundHandling::absorb, BoundHandling::reflect, BoundHandling::random);
  const auto dimension = GENERATE(1u, 2u, 3u, 7u, 30u);
  const auto size = GENERATE(1u, 3u, 13u, 40u);
  Options o;
  o.velocity = rule;
  o.bounds = bounds;
  o.swarm_size = size;
  o.seed = 5;
  o.stopping.max_iterations = 25;
  const double lower = -10.0, upper = 30.0;
  const Problem p = Problem::box(dimension, lower, upper, test::shifted_sphere(test::shift(dimension, 30)));
  const double range_norm = Eigen::VectorXd::Constant(dimension, upper - lower).norm();
  Swarm swarm(p, o);
  INFO(to_string(rule) << " / " << to_string(bounds) << ", dimension " << dimension << ", swarm " << size);
  std::size_t mismatches = 0;
  while (!swarm.done()) {
    const double diversity = swarm.step().diversity;
    if (diversity != eigen_diversity(swarm.state_json(), range_norm)) ++mismatches;
  }
  CHECK(mismatches == 0);
}
