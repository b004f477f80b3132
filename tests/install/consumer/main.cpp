// Solves two tiny problems with the installed libpso and checks the answers.
#include <cmath>
#include <iostream>

#include <psfc/pso/pso.hpp>

namespace pso = psfc::pso;

int main() {
  // Integer: the codes (1, -1, 0, 1, -1) under an L1 distance.
  const Eigen::VectorXd codes = (Eigen::VectorXd(5) << 1, -1, 0, 1, -1).finished();
  pso::Options options;
  options.seed = 3;
  options.stopping.max_iterations = 300;
  options.stopping.target_fitness = 0.0;
  const pso::Result integer = pso::minimize(
      pso::Problem::integer(5, -1, 1,
                            [&](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
                              for (Eigen::Index i = 0; i < x.rows(); ++i)
                                f(i) = (x.row(i).transpose() - codes).cwiseAbs().sum();
                            }),
      options);
  // Continuous: a 3-D sphere centred at (1, 2, 3).
  const Eigen::Vector3d centre(1, 2, 3);
  pso::Options continuous;
  continuous.stopping.max_evaluations = 6000;
  const pso::Result sphere = pso::minimize(
      pso::Problem::box(3, -5, 5,
                        [&](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
                          for (Eigen::Index i = 0; i < x.rows(); ++i)
                            f(i) = (x.row(i).transpose() - Eigen::VectorXd(centre)).squaredNorm();
                        }),
      continuous);
  const bool ok = integer.best_position == codes && (sphere.best_position - Eigen::VectorXd(centre)).norm() < 1e-4;
  std::cout << "psfc consumer: " << (ok ? "ok" : "WRONG") << " (integer " << pso::to_string(integer.stop_reason)
            << " after " << integer.evaluations << " evaluations, sphere error " << sphere.best_fitness << ")\n";
  return ok ? 0 : 1;
}
