// A counting replacement of the global operator new/delete, for the tests that prove a hot path
// allocates nothing. Include it in exactly one source file of a test executable (the
// replacement is program-wide) and compare allocation_count() before and after.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace psfc::test {
inline std::atomic<long> g_allocations{0};
inline long allocation_count() noexcept { return g_allocations.load(); }
}  // namespace psfc::test

// malloc/free pairs are what operator new/delete mean here; GCC 12 at -O1+ with sanitizers
// inlines std containers into these and reports a new/free "mismatch" that is not one.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++psfc::test::g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
