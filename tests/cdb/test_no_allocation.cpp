// The hot path allocates nothing: a counting global operator new around Controller::command
// and Controller::step on varied percepts.
#include <catch2/catch.hpp>

#include "../counting_new.hpp"

#include <random>
#include <vector>

#include "psfc/cdb/cdb.hpp"
#include "random_percept.hpp"

using namespace psfc::cdb;

TEST_CASE("Controller::command and step do not allocate", "[controller][allocation]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> range(0.1, 1.5);
  std::vector<Percept> percepts(2000);
  for (auto& p : percepts) p = psfc::test::random_percept(rng, [&](auto& g) { return range(g); }, {-3, 3, 3.2});
  const Controller controller(sfcr());
  RuleTable product = sfcr();
  product.t_norm = TNorm::product;
  const Controller product_controller(product);
  // The counter works: a vector allocates.
  const long before_check = psfc::test::allocation_count();
  { std::vector<int> v(10); (void)v; }
  REQUIRE(psfc::test::allocation_count() > before_check);

  const long before = psfc::test::allocation_count();
  double sink = 0.0;
  for (const auto& p : percepts) {
    sink += controller.command(p).v_mps;
    sink += product_controller.command(p).omega_radps;
    sink += controller.step(p).weights[3];
    sink += controller.summary(p).inputs.d_goal_m;
  }
  const long after = psfc::test::allocation_count();
  CHECK(after - before == 0);
  CHECK(sink != 0.0);
}
