// The optimiser's rollout allocates nothing per step: a counting global operator new around
// rollouts of different lengths (the count must not grow with the steps).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "psfc/cdb/controller.hpp"
#include "psfc/eval/rollout.hpp"
#include "rollout_helpers.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace psfc::eval;

TEST_CASE("rollout without a recording allocates nothing", "[rollout][allocation]") {
  const auto worlds = test::shipped_worlds();
  const psfc::cdb::Controller sfcr(psfc::cdb::sfcr());
  RolloutOptions noisy;
  noisy.noise.std_m = 0.02;
  long steps = 0;
  const long before = g_allocations.load();
  for (const auto& w : worlds) {
    steps += rollout(*w, sfcr).steps;
    steps += rollout(*w, sfcr, noisy).steps;
  }
  CHECK(g_allocations.load() - before == 0);
  CHECK(steps > 5000);  // the loop did run real rollouts
  // The counter works: a recording allocates.
  Recording rec;
  const long mid = g_allocations.load();
  (void)rollout(*worlds[0], sfcr, {}, &rec);
  CHECK(g_allocations.load() > mid);
}
