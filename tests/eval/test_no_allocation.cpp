// The optimiser's rollout allocates nothing per step: a counting global operator new around
// rollouts of different lengths (the count must not grow with the steps).
#include <catch2/catch.hpp>

#include "../counting_new.hpp"

#include "psfc/cdb/controller.hpp"
#include "psfc/eval/rollout.hpp"
#include "rollout_helpers.hpp"

using namespace psfc::eval;

TEST_CASE("rollout without a recording allocates nothing", "[rollout][allocation]") {
  const auto worlds = test::shipped_worlds();
  const psfc::cdb::Controller sfcr(psfc::cdb::sfcr());
  RolloutOptions noisy;
  noisy.noise.std_m = 0.02;
  long steps = 0;
  const long before = psfc::test::allocation_count();
  for (const auto& w : worlds) {
    steps += rollout(*w, sfcr).steps;
    steps += rollout(*w, sfcr, noisy).steps;
  }
  CHECK(psfc::test::allocation_count() - before == 0);
  CHECK(steps > 5000);  // the loop did run real rollouts
  // The counter works: a recording allocates.
  Recording rec;
  const long mid = psfc::test::allocation_count();
  (void)rollout(*worlds[0], sfcr, {}, &rec);
  CHECK(psfc::test::allocation_count() > mid);
}
