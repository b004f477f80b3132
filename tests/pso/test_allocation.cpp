// The hot path allocates nothing: once constructed, a swarm on a continuous problem steps without
// a single heap allocation (every buffer sized up front, records reserved for the horizon).
// malloc itself is counted (Eigen allocates with malloc, not operator new), so this test lives
// in its own executable.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>

#include <psfc/pso/pso.hpp>

namespace {
std::atomic<long> allocations{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define PSFC_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PSFC_TEST_ASAN 1
#endif
#endif

#ifdef PSFC_TEST_ASAN
// Under AddressSanitizer malloc is ASan's and must stay so (a malloc of our own over
// __libc_malloc hands ASan's free blocks it never allocated, and crashes before main). ASan
// calls an installed hook on every allocation it makes instead (malloc, calloc, realloc and
// operator new alike), so the same counter counts the same events.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                          void (*free_hook)(const volatile void*));
namespace {
void count_allocation(const volatile void*, std::size_t) { allocations.fetch_add(1, std::memory_order_relaxed); }
void ignore_free(const volatile void*) {}
[[maybe_unused]] const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* pointer, std::size_t size);

extern "C" void* malloc(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}
#endif

namespace pso = psfc::pso;

TEST_CASE("stepping a swarm allocates nothing, for every rule, topology and bound handling") {
  const auto rule = GENERATE(pso::VelocityRule::inertia, pso::VelocityRule::constriction, pso::VelocityRule::spso2011,
                             pso::VelocityRule::comprehensive_learning);
  const auto topology = GENERATE(pso::Topology::global_best, pso::Topology::ring, pso::Topology::von_neumann,
                                 pso::Topology::adaptive_random);
  const auto bounds = GENERATE(pso::BoundHandling::absorb, pso::BoundHandling::reflect, pso::BoundHandling::random);
  pso::Options options;
  options.velocity = rule;
  options.topology = topology;
  options.bounds = bounds;
  options.inertia = pso::InertiaSchedule::sigmoid;
  options.stopping.max_iterations = 300;
  const auto sphere = [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) f(i) = (x.row(i).array() - 3.0).square().sum();
  };
  pso::Swarm swarm(pso::Problem::box(12, -5.0, 5.0, sphere), options);
  swarm.step();
  const long before = allocations.load();
  while (!swarm.done()) swarm.step();
  const long during = allocations.load() - before;
  INFO(pso::to_string(rule) << " / " << pso::to_string(topology) << " / " << pso::to_string(bounds));
  CHECK(during == 0);
  CHECK(swarm.best().fitness < 1.0);  // it did work
}

TEST_CASE("stepping an integer swarm with mutation allocates nothing, for every rule") {
  const auto rule = GENERATE(pso::VelocityRule::inertia, pso::VelocityRule::constriction, pso::VelocityRule::spso2011,
                             pso::VelocityRule::comprehensive_learning);
  const auto bounds = GENERATE(pso::BoundHandling::absorb, pso::BoundHandling::random);
  const auto centre = GENERATE(pso::MutationCentre::position, pso::MutationCentre::personal_best);
  pso::Options options;
  options.velocity = rule;
  options.topology = pso::Topology::ring;
  options.bounds = bounds;
  options.inertia = pso::InertiaSchedule::sigmoid;
  options.mutation_probability = 0.1;
  options.mutation_centre = centre;
  options.cache = false;  // the cache's map grows by design; the update itself must not
  options.stopping.max_iterations = 200;
  const auto distance = [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) f(i) = (x.row(i).array() - 1.0).abs().sum();
  };
  pso::Swarm swarm(pso::Problem::integer(20, -1, 1, distance), options);
  swarm.step();
  const long before = allocations.load();
  while (!swarm.done()) swarm.step();
  const long during = allocations.load() - before;
  INFO(pso::to_string(rule) << " / " << pso::to_string(bounds) << " / " << pso::to_string(centre));
  CHECK(during == 0);
  CHECK(swarm.best().fitness <= 2.0);  // it did work (20 codes, 13 or so wrong at random)
}

TEST_CASE("stepping an integer swarm with local search allocates nothing") {
  const auto rule = GENERATE(pso::VelocityRule::inertia, pso::VelocityRule::comprehensive_learning);
  pso::Options options;
  options.velocity = rule;
  options.topology = pso::Topology::ring;
  options.inertia = pso::InertiaSchedule::sigmoid;
  options.local_search_stall = 1;
  options.mutation_probability = 0.05;
  options.mutation_centre = pso::MutationCentre::personal_best;
  options.cache = false;  // the cache's map grows by design; the steps themselves must not
  options.stopping.max_iterations = 200;
  std::size_t local_iterations = 0;
  const auto distance = [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) f(i) = (x.row(i).array() - 1.0).abs().sum();
  };
  pso::Swarm swarm(pso::Problem::integer(20, -1, 1, distance), options);
  swarm.step();
  const long before = allocations.load();
  while (!swarm.done()) local_iterations += swarm.step().inertia == 0.0 ? 1 : 0;
  const long during = allocations.load() - before;
  INFO(pso::to_string(rule));
  CHECK(during == 0);
  CHECK(local_iterations > 0);  // the local search did run
  CHECK(swarm.best().fitness == 0.0);
}

TEST_CASE("the counter sees allocations (the test can fail)") {
  const long before = allocations.load();
  Eigen::VectorXd v(1000);
  v.setZero();
  CHECK(allocations.load() > before);
}
