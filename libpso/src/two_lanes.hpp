#pragma once
// Two doubles (or 64-bit integers) in one 128-bit vector (GCC/Clang vector extensions: SSE2 on
// x86-64, NEON on AArch64), for the loops that the velocity update and the diversity run two
// coordinates at a time. Each lane is the same IEEE operation as the scalar code it replaces.

#include <cstdint>
#include <cstring>

namespace psfc::pso::detail {

using U64x2 = std::uint64_t __attribute__((vector_size(16)));
using I64x2 = std::int64_t __attribute__((vector_size(16)));
using F64x2 = double __attribute__((vector_size(16)));

// memcpy, not a cast: the doubles of a particle row need not be 16-byte aligned.
inline F64x2 load2(const double* p) noexcept {
  F64x2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store2(double* p, F64x2 v) noexcept { std::memcpy(p, &v, sizeof v); }

}  // namespace psfc::pso::detail
