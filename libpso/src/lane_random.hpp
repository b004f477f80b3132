#pragma once
// Two xoshiro256** generators side by side in the lanes of 128-bit vectors (GCC/Clang vector
// extensions: SSE2 on x86-64, NEON on AArch64). The velocity update needs two random
// coefficients per coordinate; with one scalar generator its serial chain was the largest part of
// libpso's bookkeeping (results/baseline-functions.md), with two lanes one step serves two
// coordinates. Each lane does exactly the scalar generator's integer arithmetic (×5 and ×9 as
// shifts and adds), so the stream is fixed bit for bit on every machine.

#include <array>
#include <bit>
#include <cstdint>

#include "two_lanes.hpp"

namespace psfc::pso::detail {

class LaneRandom {
 public:
  /// Lane k's state words are words[4k .. 4k + 3] (the layout of the swarm's state JSON).
  explicit LaneRandom(const std::array<std::uint64_t, 8>& words) noexcept {
    s0_ = U64x2{words[0], words[4]};
    s1_ = U64x2{words[1], words[5]};
    s2_ = U64x2{words[2], words[6]};
    s3_ = U64x2{words[3], words[7]};
  }

  std::array<std::uint64_t, 8> words() const noexcept {
    return {s0_[0], s1_[0], s2_[0], s3_[0], s0_[1], s1_[1], s2_[1], s3_[1]};
  }

  /// One xoshiro256** step in both lanes.
  U64x2 next() noexcept {
    const U64x2 times5 = (s1_ << 2) + s1_;
    const U64x2 rotated = (times5 << 7) | (times5 >> 57);
    const U64x2 result = (rotated << 3) + rotated;  // × 9
    const U64x2 t = s1_ << 17;
    s2_ ^= s0_;
    s3_ ^= s1_;
    s1_ ^= s2_;
    s0_ ^= s3_;
    s2_ ^= t;
    s3_ = (s3_ << 45) | (s3_ >> 19);
    return result;
  }

  /// The high and low 32 bits of each lane as uniforms in [0, 1), exactly (2^52 + u) − 2^52 = u
  /// scaled by 2^-32, the same values as a scalar conversion.
  static F64x2 high_uniform(U64x2 r) noexcept { return to_uniform(r >> 32); }
  static F64x2 low_uniform(U64x2 r) noexcept { return to_uniform(r & 0xffffffffULL); }

 private:
  static F64x2 to_uniform(U64x2 u32) noexcept {
    const U64x2 bits = u32 | 0x4330000000000000ULL;  // the double 2^52 + u
    return (std::bit_cast<F64x2>(bits) - 0x1.0p52) * 0x1.0p-32;
  }

  U64x2 s0_, s1_, s2_, s3_;
};

}  // namespace psfc::pso::detail
