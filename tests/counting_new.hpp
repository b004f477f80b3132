// A counting replacement of the global operator new/delete, for the tests that prove a hot path
// allocates nothing. Include it in exactly one source file of a test executable (the
// replacement is program-wide) and compare allocation_count() before and after.
//
// Every replaceable form is replaced (plain, array, nothrow, aligned, sized), all on malloc /
// aligned_alloc and free. A form left out would fall back to the runtime's own operator new
// (with AddressSanitizer: ASan's, which tags the block "operator new") while our delete frees it
// with free(): ASan rightly reports alloc-dealloc-mismatch. With the full set every block is
// malloc'ed and free'd, which ASan checks as a consistent pair, and no allocation escapes the
// count.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace psfc::test {
inline std::atomic<long> g_allocations{0};
inline long allocation_count() noexcept { return g_allocations.load(); }

inline void* counted_malloc(std::size_t size) noexcept {
  ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
inline void* counted_aligned_alloc(std::size_t size, std::align_val_t alignment) noexcept {
  ++g_allocations;
  const auto align = static_cast<std::size_t>(alignment);
  // aligned_alloc wants a size that is a multiple of the alignment (C11 7.22.3.1).
  const std::size_t rounded = (size == 0 ? align : (size + align - 1) / align * align);
  return std::aligned_alloc(align, rounded);
}
}  // namespace psfc::test

// malloc/free pairs are what operator new/delete mean here; GCC 12 at -O1+ with sanitizers
// inlines std containers into these and reports a new/free "mismatch" that is not one.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (void* p = psfc::test::counted_malloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return psfc::test::counted_malloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return psfc::test::counted_malloc(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  if (void* p = psfc::test::counted_aligned_alloc(size, alignment)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) { return operator new(size, alignment); }
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return psfc::test::counted_aligned_alloc(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return psfc::test::counted_aligned_alloc(size, alignment);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop
