#pragma once
// Command fusion, SPEC §4.4 (paper eq. 6): Y = sum BW_i Y_i / sum BW_i, for v and omega apart.

#include <array>

#include "psfc/cdb/bbc.hpp"
#include "psfc/cdb/percept.hpp"

namespace psfc::cdb {

struct Fused {
  Command command;   // the fused command; (0, 0) when every weight is 0 (SPEC §4.3)
  bool zero_weight;  // every weight was 0
};

// Behaviours with weight 0 do not take part (their command may be anything, even unset).
inline Fused fuse(const std::array<double, kBehaviourCount>& weights,
                  const std::array<Command, kBehaviourCount>& commands) noexcept {
  double sum = 0.0;
  double v = 0.0;
  double omega = 0.0;
  for (int i = 0; i < kBehaviourCount; ++i) {
    if (!(weights[i] > 0.0)) continue;
    sum += weights[i];
    v += weights[i] * commands[i].v_mps;
    omega += weights[i] * commands[i].omega_radps;
  }
  if (!(sum > 0.0)) return {{0.0, 0.0}, true};
  return {{v / sum, omega / sum}, false};
}

}  // namespace psfc::cdb
