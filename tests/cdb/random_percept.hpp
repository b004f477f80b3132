// Random percepts for property tests and benchmarks. The draw order is fixed (16 sonars, then
// x, y, heading, target x, target y), so one seed names the same percepts in every file.
#pragma once

#include <random>

#include "psfc/cdb/percept.hpp"

namespace psfc::test {

// Where the pose and the target are drawn: x, y, target x, target y uniform in [min_m, max_m],
// the heading uniform in [-heading_limit_rad, heading_limit_rad].
struct PerceptBox {
  double min_m;              // [m]
  double max_m;              // [m]
  double heading_limit_rad;  // [rad]
};

// Every sonar reading from `sonar(rng)`, pose and target uniform in `box`.
template <class SonarDraw>
psfc::cdb::Percept random_percept(std::mt19937_64& rng, SonarDraw&& sonar, const PerceptBox& box) {
  std::uniform_real_distribution<double> pos(box.min_m, box.max_m);
  std::uniform_real_distribution<double> ang(-box.heading_limit_rad, box.heading_limit_rad);
  psfc::cdb::Percept p{};
  for (auto& s : p.sonar_m) s = sonar(rng);
  p.x_m = pos(rng);
  p.y_m = pos(rng);
  p.heading_rad = ang(rng);
  p.target_x_m = pos(rng);
  p.target_y_m = pos(rng);
  return p;
}

}  // namespace psfc::test
